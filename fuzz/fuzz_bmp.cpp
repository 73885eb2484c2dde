// libFuzzer target: BMP (phong's own reader: every header, depth, bitfields and palette),
// then the mip chain both back ends sample. Seeds: build/asan/fuzz/seeds/bmp/ (fuzz_seeds.cpp).
#include "fuzz_support.hpp"
#include "image/texture_formats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return phong::fuzz::imageFileTarget("bmp", ".bmp", phong::readBmp, data, size);
}
