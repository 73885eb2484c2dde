// libFuzzer target: WebP through libwebp (the size checks before decoding, and the decode into our buffer),
// then the mip chain both back ends sample. Seeds: build/asan/fuzz/seeds/webp/ (fuzz_seeds.cpp).
#include "fuzz_support.hpp"
#include "image/texture_formats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return phong::fuzz::imageFileTarget("webp", ".webp", phong::readWebp, data, size);
}
