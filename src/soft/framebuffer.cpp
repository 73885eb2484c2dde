// Framebuffer: clear and store with llvmpipe's float → unorm8 conversion (cvtps2dq).
#include "soft/framebuffer.hpp"

#include "shading/phong.hpp"

#include <algorithm>
#include <cstring>

namespace phong::soft {

Framebuffer makeFramebuffer(Image& image, glm::vec4 background) {
    Framebuffer fb;
    fb.image = &image;
    for (int i = 0; i < 4; ++i) fb.background[i] = shading::toUnorm8(background[i]);
    return fb;
}

void fillBackground(const Framebuffer& fb, int x0, int y0, int w, int h) {
    Image& img = *fb.image;
    int x1 = std::min(x0 + w, img.width), y1 = std::min(y0 + h, img.height);
    if (x1 <= x0) return;
    // One row of the background, then a memcpy per row (in pieces of 64 pixels).
    std::uint8_t pattern[64 * 4];
    for (int i = 0; i < 64; ++i) std::memcpy(pattern + 4 * i, fb.background, 4);
    for (int y = y0; y < y1; ++y) {
        std::uint8_t* row = img.at(x0, img.height - 1 - y);
        for (int x = x0; x < x1; x += 64) {
            int n = std::min(64, x1 - x);
            std::memcpy(row + 4 * (x - x0), pattern, std::size_t(n) * 4);
        }
    }
}

void storeBackground(const Framebuffer& fb, int x, int y, unsigned laneMask) {
    Image& img = *fb.image;
    for (int i = 0; i < 4; ++i) {
        int px = x + (i & 1), py = y + (i >> 1);
        if (!(laneMask & (1u << i)) || px >= img.width || py >= img.height) continue;
        std::memcpy(img.at(px, img.height - 1 - py), fb.background, 4);
    }
}

void storeQuad(const Framebuffer& fb, int x, int y, unsigned laneMask, const QuadColour& c) {
    using namespace simd;
    const F4 scale = splat(255.0f);
    alignas(16) std::int32_t r[4], g[4], b[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(r), _mm_cvtps_epi32(clamp(c.r, 0.0f, 1.0f) * scale));
    _mm_store_si128(reinterpret_cast<__m128i*>(g), _mm_cvtps_epi32(clamp(c.g, 0.0f, 1.0f) * scale));
    _mm_store_si128(reinterpret_cast<__m128i*>(b), _mm_cvtps_epi32(clamp(c.b, 0.0f, 1.0f) * scale));
    Image& img = *fb.image;
    for (int i = 0; i < 4; ++i) {
        int px = x + (i & 1), py = y + (i >> 1);
        if (!(laneMask & (1u << i)) || px >= img.width || py >= img.height) continue;
        std::uint8_t* p = img.at(px, img.height - 1 - py);
        p[0] = std::uint8_t(r[i]), p[1] = std::uint8_t(g[i]), p[2] = std::uint8_t(b[i]), p[3] = 255;
    }
}

} // namespace phong::soft
