// Sampler, AVX-512 part: four quads (16 pixels: quad q in lanes 4q..4q+3) in one pass, one
// mip level per 16-lane vector (the filtering: sampler_avx512_filter.hpp, which the packed
// lanes' sampler_lanes_avx512.cpp shares). Compiled with the AVX-512 flags and no FMA
// contraction (CMakeLists.txt); the AVX-512 fragment shader calls it only where avx512Available().
//
// Consumes: Texture levels and the (s, t) of 4 quads.
// Produces: their red, green and blue exactly as 4 calls of sampleQuadAvx2 would (sampler_test.cpp
//           compares them): each quad's LOD and mip pair as sampler_lod.hpp computes them
//           (in vectors, the same operations), the filtering is sampler_avx2.cpp's integer
//           arithmetic lane for lane. Where the 4
//           quads do not share their mip levels (a LOD step crossing the batch), or the filter
//           is Nearest, each quad goes through sampleQuadAvx2.
#include "soft/sampler_avx512_filter.hpp"

#include <cstring>

namespace phong::soft::detail {

using namespace filter16;

namespace {

// Each quad on its own, through the AVX2 sampler.
void sampleEachQuad(const Texture& texture, const float* s, const float* t, QuadsRgb& out) {
    for (int q = 0; q < 4; ++q) {
        QuadCoords coords;
        std::memcpy(coords.s, s + 4 * q, sizeof coords.s);
        std::memcpy(coords.t, t + 4 * q, sizeof coords.t);
        const QuadColours c = sampleQuadAvx2(texture, coords);
        std::memcpy(out.r + 4 * q, c.r, sizeof c.r);
        std::memcpy(out.g + 4 * q, c.g, sizeof c.g);
        std::memcpy(out.b + 4 * q, c.b, sizeof c.b);
    }
}

// The 4 quads' texels as RGBA8 where one vector pass serves them (false: Nearest, or more
// than 16 levels and the quads straddle a level step; sampleEachQuad then).
bool packedTexels(const Texture& texture, __m512 s16, __m512 t16, __m512i& rgba) {
    if (!vectorFilter(texture)) return false;
    if (texture.filter != Filter::Trilinear) {
        rgba = filterLevels(texture, oneLevel(texture.levels[0]), oneLevel(texture.levels[0]), _mm512_setzero_si512(),
                            s16, t16);
        return true;
    }
    return trilinearTexels(texture, mipLanes(texture, s16, t16), s16, t16, rgba);
}

// The framebuffer's conversion (clamp, × 255, round to nearest even) of a channel's floats.
__m512i unorm8(const float* v) {
    const __m512 c = _mm512_min_ps(_mm512_max_ps(_mm512_loadu_ps(v), _mm512_setzero_ps()), _mm512_set1_ps(1.0f));
    return _mm512_cvtps_epi32(_mm512_mul_ps(c, _mm512_set1_ps(255.0f)));
}

// k · (1/255), as channel() makes it, times 255 lies within 0.25 of k for every 8-bit k: the
// framebuffer's rounding gives each channel back unchanged (sampleQuadsRgba8Avx512).
constexpr bool channelsRoundTrip() {
    for (int k = 0; k < 256; ++k) {
        const float back = float(k) * static_cast<float>(1.0 / 255.0) * 255.0f;
        if (back - float(k) > 0.25f || float(k) - back > 0.25f) return false;
    }
    return true;
}
static_assert(channelsRoundTrip());

} // namespace

void sampleQuadsAvx512(const Texture& texture, const float* s, const float* t, QuadsRgb& out) {
    __m512i rgba;
    if (!packedTexels(texture, _mm512_loadu_ps(s), _mm512_loadu_ps(t), rgba)) return sampleEachQuad(texture, s, t, out);
    _mm512_storeu_ps(out.r, channel(rgba, 0));
    _mm512_storeu_ps(out.g, channel(rgba, 8));
    _mm512_storeu_ps(out.b, channel(rgba, 16));
}

namespace {

// sampleEachQuad's colours as RGBA8, alpha 255, as the framebuffer converts them.
void eachQuadRgba8(const Texture& texture, const float* s, const float* t, std::uint32_t out[16]) {
    QuadsRgb c;
    sampleEachQuad(texture, s, t, c);
    const __m512i rgb = _mm512_or_si512(unorm8(c.r), _mm512_slli_epi32(unorm8(c.g), 8));
    storeRgba8(_mm512_or_si512(rgb, _mm512_slli_epi32(unorm8(c.b), 16)), out);
}

} // namespace

void sampleQuadsRgba8Avx512(const Texture& texture, const float* s, const float* t, std::uint32_t out[16]) {
    __m512i rgba;
    if (!packedTexels(texture, _mm512_loadu_ps(s), _mm512_loadu_ps(t), rgba)) return eachQuadRgba8(texture, s, t, out);
    storeRgba8(rgba, out);
}

namespace {

// sampleSpansRgba8Avx512's work, each batch's 16 texels (RGBA8, alpha 255) handed to put(k, rgba).
template <class Put>
[[gnu::always_inline]] inline void sampleSpans(const Texture& texture, const float* s, const float* t, int count,
                                               Put put) {
    const __m512i alpha = _mm512_set1_epi32(std::int32_t(0xFF000000u));
    if (!vectorFilter(texture) || texture.filter != Filter::Trilinear) {
        for (int k = 0; k < count; ++k) {
            alignas(64) std::uint32_t rgba[16];
            sampleQuadsRgba8Avx512(texture, s + 16 * k, t + 16 * k, rgba);
            put(k, _mm512_load_si512(rgba));
        }
        return;
    }
    // Every batch's LOD first: these chains have no branch and run side by side; each
    // batch's filtering then starts from its levels instead of waiting for them.
    MipLanes mip[kMaxSpanBatches];
    for (int k = 0; k < count; ++k)
        mip[k] = mipLanes(texture, _mm512_loadu_ps(s + 16 * k), _mm512_loadu_ps(t + 16 * k));
    for (int k = 0; k < count; ++k) {
        __m512i rgba;
        if (trilinearTexels(texture, mip[k], _mm512_loadu_ps(s + 16 * k), _mm512_loadu_ps(t + 16 * k), rgba)) {
            put(k, _mm512_or_si512(rgba, alpha));
        } else {
            alignas(64) std::uint32_t each[16];
            eachQuadRgba8(texture, s + 16 * k, t + 16 * k, each);
            put(k, _mm512_load_si512(each));
        }
    }
}

} // namespace

void sampleSpansRgba8Avx512(const Texture& texture, const float* s, const float* t, int count, std::uint32_t* out) {
    sampleSpans(texture, s, t, count, [out](int k, __m512i rgba) { _mm512_storeu_si512(out + 16 * k, rgba); });
}

void sampleSpansToRowsAvx512(const Texture& texture, const float* s, const float* t, int count, std::uint8_t* row0,
                             std::uint8_t* row1) {
    sampleSpans(texture, s, t, count, [row0, row1](int k, __m512i rgba) {
        // Lanes are quad pixels (x, y), (x+1, y), (x, y+1), (x+1, y+1) of 4 quads: rows apart.
        rgba = _mm512_permutexvar_epi32(_mm512_setr_epi32(0, 1, 4, 5, 8, 9, 12, 13, 2, 3, 6, 7, 10, 11, 14, 15), rgba);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(row0 + 32 * k), _mm512_castsi512_si256(rgba));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(row1 + 32 * k), _mm512_extracti64x4_epi64(rgba, 1));
    });
}

} // namespace phong::soft::detail
