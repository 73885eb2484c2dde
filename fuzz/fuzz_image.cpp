// libFuzzer target: every format readImage knows by its signature (PNG, JPEG, BMP, WebP; TGA
// by its footer), then the mip chain both back ends sample (Texture::fromImage).
#include "fuzz_support.hpp"
#include "image/png.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return phong::fuzz::imageFileTarget("image", "", phong::readImage, data, size);
}
