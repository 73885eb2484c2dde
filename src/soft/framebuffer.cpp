// Framebuffer: clear and store with llvmpipe's float → unorm8 conversion (cvtps2dq).
#include "soft/framebuffer.hpp"

#include "soft/fragment_stage.hpp"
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

namespace {

// With AVX-512 the aligned middle of each row goes 64 bytes a store, a quarter of the stores
// (stores are what this machine's cores issue slowest: design notes, "Session 12"); the
// background-only frame's tile pass went 0.16–0.17 → 0.15–0.16 ms, the rest is memory's.
__attribute__((target("avx512f"))) void fillRowsAvx512(Image& img, int x0, int x1, int y0, int y1,
                                                      std::uint32_t pixel) {
    const __m128i four = _mm_set1_epi32(std::int32_t(pixel));
    const __m512i sixteen = _mm512_set1_epi32(std::int32_t(pixel));
    for (int y = y0; y < y1; ++y) {
        std::uint8_t* p = img.at(x0, img.height - 1 - y);
        std::uint8_t* end = p + std::size_t(x1 - x0) * 4;
        for (; p < end && (reinterpret_cast<std::uintptr_t>(p) & 15) != 0; p += 4) std::memcpy(p, &pixel, 4);
        for (; p + 16 <= end && (reinterpret_cast<std::uintptr_t>(p) & 63) != 0; p += 16)
            _mm_stream_si128(reinterpret_cast<__m128i*>(p), four);
        for (; p + 64 <= end; p += 64) _mm512_stream_si512(reinterpret_cast<__m512i*>(p), sixteen);
        for (; p + 16 <= end; p += 16) _mm_stream_si128(reinterpret_cast<__m128i*>(p), four);
        for (; p < end; p += 4) std::memcpy(p, &pixel, 4);
    }
}

} // namespace

// Most of a frame is often background (the chapter's teapot covers 7 % of a 1080p frame):
// streaming stores write it without first reading each line into the cache, which halves
// the memory traffic of 8 MB per frame. Unaligned heads and tails go pixel by pixel.
void fillBackground(const Framebuffer& fb, int x0, int y0, int w, int h) {
    Image& img = *fb.image;
    int x1 = std::min(x0 + w, img.width), y1 = std::min(y0 + h, img.height);
    if (x1 <= x0) return;
    std::uint32_t pixel;
    std::memcpy(&pixel, fb.background, 4);
    if (avx512Available()) return fillRowsAvx512(img, x0, x1, y0, y1, pixel);
    const __m128i four = _mm_set1_epi32(std::int32_t(pixel));
    for (int y = y0; y < y1; ++y) {
        std::uint8_t* p = img.at(x0, img.height - 1 - y);
        std::uint8_t* end = p + std::size_t(x1 - x0) * 4;
        for (; p < end && (reinterpret_cast<std::uintptr_t>(p) & 15) != 0; p += 4) std::memcpy(p, &pixel, 4);
        for (; p + 16 <= end; p += 16) _mm_stream_si128(reinterpret_cast<__m128i*>(p), four);
        for (; p < end; p += 4) std::memcpy(p, &pixel, 4);
    }
    // Streaming stores are weakly ordered: the thread pool fences once after a thread's last job
    // (ThreadPool::runJobs), before the frame is done, instead of draining them here per tile.
}

namespace {

// The quad's 4 pixels as RGBA8, one per 32-bit lane (alpha 255).
__m128i packQuad(const QuadColour& c) {
    using namespace simd;
    const F4 scale = splat(255.0f);
    const __m128i r = _mm_cvtps_epi32(clamp(c.r, 0.0f, 1.0f) * scale);
    const __m128i g = _mm_cvtps_epi32(clamp(c.g, 0.0f, 1.0f) * scale);
    const __m128i b = _mm_cvtps_epi32(clamp(c.b, 0.0f, 1.0f) * scale);
    const __m128i rgb = _mm_or_si128(r, _mm_or_si128(_mm_slli_epi32(g, 8), _mm_slli_epi32(b, 16)));
    return _mm_or_si128(rgb, _mm_set1_epi32(std::int32_t(0xFF000000u)));
}

// Writes the lanes of `laneMask` of `pixels` (lane i = quad pixel i, as storeQuad's).
// Inside the image both rows of the quad are read, merged and written back 8 bytes at a
// time — no branch per lane, whose outcome partial quads make unpredictable. A quad is
// never split between tiles, so no other thread writes its pixels.
void storeLanes(const Framebuffer& fb, int x, int y, unsigned laneMask, __m128i pixels) {
    Image& img = *fb.image;
    if (x + 1 < img.width && y + 1 < img.height) {
        const __m128i bits = _mm_setr_epi32(1, 2, 4, 8);
        const __m128i keep = _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(std::int32_t(laneMask)), bits), bits);
        for (int row = 0; row < 2; ++row) {
            void* p = img.at(x, img.height - 1 - (y + row));
            const __m128i old = _mm_loadl_epi64(static_cast<const __m128i*>(p));
            const __m128i mine = row ? _mm_srli_si128(pixels, 8) : pixels;
            const __m128i use = row ? _mm_srli_si128(keep, 8) : keep;
            _mm_storel_epi64(static_cast<__m128i*>(p), _mm_or_si128(_mm_and_si128(use, mine), _mm_andnot_si128(use, old)));
        }
        return;
    }
    alignas(16) std::uint32_t lane[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(lane), pixels);
    for (int i = 0; i < 4; ++i) { // the last column or row of an odd-sized image
        int px = x + (i & 1), py = y + (i >> 1);
        if ((laneMask & (1u << i)) && px < img.width && py < img.height)
            std::memcpy(img.at(px, img.height - 1 - py), &lane[i], 4);
    }
}

} // namespace

void storeQuad(const Framebuffer& fb, int x, int y, unsigned laneMask, const QuadColour& c) {
    storeLanes(fb, x, y, laneMask, packQuad(c));
}

void storeBackgroundRun(const Framebuffer& fb, int x, int y, int pixels) {
    Image& img = *fb.image;
    std::uint32_t pixel;
    std::memcpy(&pixel, fb.background, 4);
    const __m128i four = _mm_set1_epi32(std::int32_t(pixel));
    for (int r = 0; r < 2 && y + r < img.height; ++r) {
        std::uint8_t* p = img.at(x, img.height - 1 - (y + r));
        int i = 0;
        for (; i + 4 <= pixels; i += 4) _mm_storeu_si128(reinterpret_cast<__m128i*>(p + 4 * i), four);
        for (; i < pixels; ++i) std::memcpy(p + 4 * i, &pixel, 4);
    }
}

void storeBackground(const Framebuffer& fb, int x, int y, unsigned laneMask) {
    std::uint32_t pixel;
    std::memcpy(&pixel, fb.background, 4);
    storeLanes(fb, x, y, laneMask, _mm_set1_epi32(std::int32_t(pixel)));
}

} // namespace phong::soft
