// libFuzzer target: PNG and JPEG decoding (readImage picks the reader from the signature),
// then the mip chain both back ends sample (Texture::fromImage).
#include "fuzz_support.hpp"

#include "image/png.hpp"

#include <phong/error.hpp>
#include <phong/texture.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::filesystem::path path = phong::fuzz::scratchDir("image") / "input";
    phong::fuzz::writeFile(path, phong::fuzz::asText(data, size));
    try {
        phong::Image image = phong::readImage(path.string());
        if (image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * 4) __builtin_trap();
        if (image.width <= 256 && image.height <= 256) phong::Texture::fromImage(std::move(image), "input");
    } catch (const phong::Error&) {
    }
    return 0;
}
