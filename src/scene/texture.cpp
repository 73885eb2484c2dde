// Texture: consumes an RGBA8 base image; produces the mip chain both back ends sample
// (DESIGN §2), computed here once so that no driver's glGenerateMipmap is involved.
//
// The filter is Mesa's: texel (i, j) of level k+1 is a bilinear sample of level k at the
// centre of that texel, x = (i + ½)·w_k / w_{k+1} − ½ (y alike), edges clamped, with 8-bit
// weights and integer lerps as llvmpipe's RGBA8 sampler does them, first across, then down.
#include <phong/error.hpp>
#include <phong/texture.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace phong {
namespace {

// a + (b − a)·w/256, rounded as llvmpipe rounds: w in [0, 256]. C++20's >> floors negatives.
int lerp8(int a, int b, int w) { return a + (((b - a) * w + 128) >> 8); }

// Where the centre of destination texel i falls in the source axis: the two source texels
// either side (clamped to the image) and the 8-bit weight of the second.
struct Tap {
    int i0, i1, w;
};

Tap tap(int i, int sourceSize, int destSize) {
    const double x = (i + 0.5) * double(sourceSize) / double(destSize) - 0.5;
    const double x0 = std::floor(x);
    const int w = int(std::lround((x - x0) * 256.0));
    const int i0 = int(x0);
    return {std::clamp(i0, 0, sourceSize - 1), std::clamp(i0 + 1, 0, sourceSize - 1), w};
}

Image halve(const Image& src) {
    Image dst(std::max(1, src.width / 2), std::max(1, src.height / 2));
    for (int j = 0; j < dst.height; ++j) {
        const Tap ty = tap(j, src.height, dst.height);
        for (int i = 0; i < dst.width; ++i) {
            const Tap tx = tap(i, src.width, dst.width);
            const std::uint8_t* t0 = src.at(tx.i0, ty.i0);
            const std::uint8_t* t1 = src.at(tx.i1, ty.i0);
            const std::uint8_t* b0 = src.at(tx.i0, ty.i1);
            const std::uint8_t* b1 = src.at(tx.i1, ty.i1);
            std::uint8_t* out = dst.at(i, j);
            for (int c = 0; c < 4; ++c) {
                const int top = lerp8(t0[c], t1[c], tx.w);
                const int bottom = lerp8(b0[c], b1[c], tx.w);
                out[c] = std::uint8_t(lerp8(top, bottom, ty.w));
            }
        }
    }
    return dst;
}

} // namespace

Texture Texture::fromImage(Image base, std::string name) {
    const std::string what = name.empty() ? std::string("texture") : name;
    if (base.width <= 0 || base.height <= 0) throw inputError(what, 0, "the image has no pixels");
    if (base.pixels.size() != std::size_t(base.width) * std::size_t(base.height) * 4)
        throw inputError(what, 0, "the pixel buffer does not match the image size");
    Texture texture;
    texture.name = std::move(name);
    texture.levels.push_back(std::move(base));
    while (texture.levels.back().width > 1 || texture.levels.back().height > 1)
        texture.levels.push_back(halve(texture.levels.back()));
    return texture;
}

std::shared_ptr<const Texture> whiteTexture() {
    static const std::shared_ptr<const Texture> white = [] {
        Image pixel(1, 1);
        std::fill(pixel.pixels.begin(), pixel.pixels.end(), std::uint8_t{255});
        return std::make_shared<const Texture>(Texture::fromImage(std::move(pixel), "builtin:white"));
    }();
    return white;
}

} // namespace phong
