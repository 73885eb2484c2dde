// phong::readImage in the browser, where libpng and libjpeg are not available to em++:
// consumes PATH.rgba, which the page writes beside each PNG/JPEG it is given after decoding
// it with the browser's own decoder (little-endian uint32 width, height, then RGBA8 rows,
// top row first); produces the Image the project's loaders (OBJ/MTL map_Kd) ask for.
#include "image/png.hpp"

#include <phong/error.hpp>

#include <cstdint>
#include <fstream>

namespace phong {

Image readImage(const std::string& path) {
    std::ifstream in(path + ".rgba", std::ios::binary);
    if (!in) throw inputError(path, 0, "not given to the page, or not a PNG/JPEG the browser could decode");
    std::uint32_t header[2] = {0, 0};
    in.read(reinterpret_cast<char*>(header), sizeof header);
    if (!in || header[0] < 1 || header[1] < 1 || header[0] > std::uint32_t(kMaxTextureSide) ||
        header[1] > std::uint32_t(kMaxTextureSide) || (long long)header[0] * header[1] > kMaxTexturePixels)
        throw inputError(path, 0, "image size out of range");
    Image image(static_cast<int>(header[0]), static_cast<int>(header[1]));
    in.read(reinterpret_cast<char*>(image.pixels.data()), std::streamsize(image.pixels.size()));
    if (!in) throw inputError(path, 0, "truncated pixels");
    return image;
}

} // namespace phong
