// libFuzzer target: TGA (phong's own reader: every type, depth, RLE and colour map),
// then the mip chain both back ends sample. Seeds: build/asan/fuzz/seeds/tga/ (fuzz_seeds.cpp).
#include "fuzz_support.hpp"
#include "image/texture_formats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return phong::fuzz::imageFileTarget("tga", ".tga", phong::readTga, data, size);
}
