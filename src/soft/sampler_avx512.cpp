// Sampler, AVX-512 part: four quads (16 pixels: quad q in lanes 4q..4q+3) in one pass, one
// mip level per 16-lane vector, with 16-lane gathers. This file alone is compiled with the
// AVX-512 flags and no FMA contraction (CMakeLists.txt); the AVX-512 fragment shader calls it
// only where avx512Available().
//
// Consumes: Texture levels and the (s, t) of 4 quads.
// Produces: their red, green and blue exactly as 4 calls of sampleQuadAvx2 would (sampler_test.cpp
//           compares them): each quad's LOD and mip pair as sampler_lod.hpp computes them
//           (in vectors, the same operations), the filtering is sampler_avx2.cpp's integer
//           arithmetic lane for lane. Where the 4
//           quads do not share their mip levels (a LOD step crossing the batch), or the filter
//           is Nearest, each quad goes through sampleQuadAvx2.
#include "soft/sampler.hpp"
#include "soft/sampler_lod.hpp"

#include <algorithm>

#if !defined(__AVX512F__) || !defined(__AVX512BW__)
#error "sampler_avx512.cpp must be compiled with -mavx512f -mavx512bw"
#endif

#include <cstring>
#include <immintrin.h>

namespace phong::soft::detail {

namespace {

struct Axis16 {
    __m512i i0, i1, weight; // 16 × int32
};

// sampler_avx2.cpp's linearAxis, 16 lanes on one level of `size` texels along this axis.
Axis16 linearAxis(__m512 s, int size, bool repeat, bool basePot) {
    const __m512i one = _mm512_set1_epi32(1), last = _mm512_set1_epi32(size - 1);
    const __m512i minus128 = _mm512_set1_epi32(-128), mask255 = _mm512_set1_epi32(255);
    if (repeat && !basePot) {
        const __m512 f = _mm512_sub_ps(s, _mm512_roundscale_ps(s, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
        const __m512 scaled = _mm512_mul_ps(_mm512_mul_ps(f, _mm512_set1_ps(float(size))), _mm512_set1_ps(256.0f));
        const __m512i c = _mm512_add_epi32(_mm512_cvtps_epi32(scaled), minus128);
        __m512i i0 = _mm512_srai_epi32(c, 8);
        i0 = _mm512_mask_mov_epi32(i0, _mm512_cmplt_epi32_mask(i0, _mm512_setzero_si512()), last); // negative → last
        i0 = _mm512_min_epi32(i0, last);
        const __m512i i1 = _mm512_maskz_add_epi32(_mm512_cmpneq_epi32_mask(i0, last), i0, one);
        return {i0, i1, _mm512_and_si512(c, mask255)};
    }
    const __m512 scale = _mm512_set1_ps(float(size << 8));
    const __m512i c = _mm512_add_epi32(_mm512_cvtps_epi32(_mm512_mul_ps(s, scale)), minus128);
    const __m512i i = _mm512_srai_epi32(c, 8), i1 = _mm512_add_epi32(i, one);
    if (repeat) return {_mm512_and_si512(i, last), _mm512_and_si512(i1, last), _mm512_and_si512(c, mask255)};
    const __m512i zero = _mm512_setzero_si512();
    return {_mm512_min_epi32(_mm512_max_epi32(i, zero), last), _mm512_min_epi32(_mm512_max_epi32(i1, zero), last),
            _mm512_and_si512(c, mask255)};
}

// sampler_avx2.cpp's lerp16: a + (((b − a)·w + 128) >> 8) on 32 × u16 lanes of 8-bit values.
__m512i lerp16(__m512i a, __m512i b, __m512i w) {
    __m512i sum = _mm512_slli_epi16(a, 8);
    sum = _mm512_add_epi16(sum, _mm512_mullo_epi16(w, b));
    sum = _mm512_sub_epi16(sum, _mm512_mullo_epi16(w, a));
    sum = _mm512_add_epi16(sum, _mm512_set1_epi16(128));
    return _mm512_srli_epi16(sum, 8);
}

// Per-lane weights 0..255 → u16 lanes laid out as _mm512_unpack{lo,hi}_epi8 lay out texels
// (within each 128-bit quad): lo = pixels 0, 1, hi = pixels 2, 3, each weight 4 times.
void broadcastWeights(__m512i w, __m512i& lo, __m512i& hi) {
    const __m512i both = _mm512_or_si512(w, _mm512_slli_epi32(w, 16));
    lo = _mm512_unpacklo_epi32(both, both);
    hi = _mm512_unpackhi_epi32(both, both);
}

// Bilinear filtering of 16 pixels on one level: 8-bit RGBA in u16 lanes (lo, hi as above).
void bilinear(const Image& level, const Axis16& x, const Axis16& y, __m512i& lo, __m512i& hi) {
    const __m512i width = _mm512_set1_epi32(level.width);
    const __m512i row0 = _mm512_mullo_epi32(y.i0, width), row1 = _mm512_mullo_epi32(y.i1, width);
    const void* base = level.pixels.data();
    const __m512i v00 = _mm512_i32gather_epi32(_mm512_add_epi32(row0, x.i0), base, 4);
    const __m512i v01 = _mm512_i32gather_epi32(_mm512_add_epi32(row0, x.i1), base, 4);
    const __m512i v10 = _mm512_i32gather_epi32(_mm512_add_epi32(row1, x.i0), base, 4);
    const __m512i v11 = _mm512_i32gather_epi32(_mm512_add_epi32(row1, x.i1), base, 4);
    __m512i wxLo, wxHi, wyLo, wyHi;
    broadcastWeights(x.weight, wxLo, wxHi);
    broadcastWeights(y.weight, wyLo, wyHi);
    const __m512i zero = _mm512_setzero_si512();
    const __m512i topLo = lerp16(_mm512_unpacklo_epi8(v00, zero), _mm512_unpacklo_epi8(v01, zero), wxLo);
    const __m512i topHi = lerp16(_mm512_unpackhi_epi8(v00, zero), _mm512_unpackhi_epi8(v01, zero), wxHi);
    const __m512i botLo = lerp16(_mm512_unpacklo_epi8(v10, zero), _mm512_unpacklo_epi8(v11, zero), wxLo);
    const __m512i botHi = lerp16(_mm512_unpackhi_epi8(v10, zero), _mm512_unpackhi_epi8(v11, zero), wxHi);
    lo = lerp16(topLo, botLo, wyLo);
    hi = lerp16(topHi, botHi, wyHi);
}

void bilinear(const Texture& texture, const Image& level, __m512 s, __m512 t, __m512i& lo, __m512i& hi) {
    const bool repeat = texture.wrap == Wrap::Repeat;
    const Axis16 x = linearAxis(s, level.width, repeat, lod::isPowerOfTwo(texture.width()));
    const Axis16 y = linearAxis(t, level.height, repeat, lod::isPowerOfTwo(texture.height()));
    bilinear(level, x, y, lo, hi);
}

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

// lod::quadLod and lod::mipBlend (sampler_lod.hpp) for 4 quads, every lane of a quad
// holding its quad's result: the same float operations, unfused, in the same order, so each
// quad's level and weight are exactly the scalar ones. floor by roundps equals floorFast
// (which only differs for −0, where the level and weight come out the same).
struct MipLanes {
    __m512i level0, weight;
};

MipLanes mipLanes(const Texture& texture, __m512 s, __m512 t) {
    const __m512 w = _mm512_set1_ps(float(texture.width())), h = _mm512_set1_ps(float(texture.height()));
    const __m512 s0 = _mm512_permute_ps(s, 0x00), s1 = _mm512_permute_ps(s, 0x55), s2 = _mm512_permute_ps(s, 0xAA);
    const __m512 t0 = _mm512_permute_ps(t, 0x00), t1 = _mm512_permute_ps(t, 0x55), t2 = _mm512_permute_ps(t, 0xAA);
    const __m512 sx = _mm512_mul_ps(w, _mm512_sub_ps(s1, s0)), sy = _mm512_mul_ps(w, _mm512_sub_ps(s2, s0));
    const __m512 tx = _mm512_mul_ps(h, _mm512_sub_ps(t1, t0)), ty = _mm512_mul_ps(h, _mm512_sub_ps(t2, t0));
    const __m512 rhoX = _mm512_add_ps(_mm512_mul_ps(sx, sx), _mm512_mul_ps(tx, tx));
    const __m512 rhoY = _mm512_add_ps(_mm512_mul_ps(sy, sy), _mm512_mul_ps(ty, ty));
    const __m512i bits = _mm512_castps_si512(_mm512_max_ps(rhoX, rhoY)); // rhoX > rhoY ? rhoX : rhoY
    const __m512i exponent = _mm512_sub_epi32(_mm512_and_si512(_mm512_srli_epi32(bits, 23), _mm512_set1_epi32(0xff)),
                                              _mm512_set1_epi32(128));
    const __m512 mantissa = _mm512_castsi512_ps(
        _mm512_or_si512(_mm512_and_si512(bits, _mm512_set1_epi32(0x007fffff)), _mm512_set1_epi32(0x3f800000)));
    const __m512 lod = _mm512_mul_ps(_mm512_set1_ps(0.5f), _mm512_add_ps(_mm512_cvtepi32_ps(exponent), mantissa));
    const __m512 floorLod = _mm512_roundscale_ps(lod, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    const __m512 frac = _mm512_sub_ps(lod, floorLod);
    const __m512i level0 = _mm512_cvttps_epi32(floorLod); // NaN, out of range → INT_MIN
    const __m512i last = _mm512_set1_epi32(std::max(int(texture.levels.size()) - 1, 0));
    // level0 < 0 or ≥ last: clamped, weight 0; otherwise trunc(frac · 256) clamped to 0..255.
    const __mmask16 inside =
        _mm512_cmpge_epi32_mask(level0, _mm512_setzero_si512()) & _mm512_cmplt_epi32_mask(level0, last);
    const __m512i weight = _mm512_min_epi32(
        _mm512_max_epi32(_mm512_cvttps_epi32(_mm512_mul_ps(frac, _mm512_set1_ps(256.0f))), _mm512_setzero_si512()),
        _mm512_set1_epi32(255));
    const __m512i clamped = _mm512_min_epi32(_mm512_max_epi32(level0, _mm512_setzero_si512()), last);
    return {clamped, _mm512_maskz_mov_epi32(inside, weight)};
}

} // namespace

void sampleQuadsAvx512(const Texture& texture, const float* s, const float* t, QuadsRgb& out) {
    if (texture.filter == Filter::Nearest || texture.levels.empty() || texture.levels[0].empty())
        return sampleEachQuad(texture, s, t, out);
    const __m512 s16 = _mm512_loadu_ps(s), t16 = _mm512_loadu_ps(t);
    int level0 = 0;
    __m512i weight = _mm512_setzero_si512();
    if (texture.filter == Filter::Trilinear) {
        const MipLanes mip = mipLanes(texture, s16, t16);
        level0 = _mm_cvtsi128_si32(_mm512_castsi512_si128(mip.level0));
        // A quad of weight > 0 blends level0 with level0 + 1; the others use level0 alone, so
        // the 4 quads share their levels where level0 agrees. Else each quad on its own.
        if (_mm512_cmpneq_epi32_mask(mip.level0, _mm512_set1_epi32(level0))) return sampleEachQuad(texture, s, t, out);
        weight = mip.weight;
    }
    __m512i lo, hi;
    bilinear(texture, texture.levels[std::size_t(level0)], s16, t16, lo, hi);
    if (_mm512_test_epi32_mask(weight, weight)) {
        // lp_build_sample_mipmap's level blend; a quad of weight 0 keeps its level-0 value
        // (a + ((b − a)·0 + 128) >> 8 = a), as the AVX2 sampler, which skips the blend then.
        __m512i lo1, hi1;
        bilinear(texture, texture.levels[std::size_t(level0 + 1)], s16, t16, lo1, hi1);
        const __m512i w16 = _mm512_or_si512(weight, _mm512_slli_epi32(weight, 16));
        lo = lerp16(lo, lo1, w16);
        hi = lerp16(hi, hi1, w16);
    }
    // Back to RGBA8 per 32-bit lane (pixels 0..3 of each quad in order), then v · (1/255).
    const __m512i rgba = _mm512_packus_epi16(lo, hi);
    const __m512 scale = _mm512_set1_ps(static_cast<float>(1.0 / 255.0));
    const __m512i byte = _mm512_set1_epi32(255);
    _mm512_storeu_ps(out.r, _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_and_si512(rgba, byte)), scale));
    _mm512_storeu_ps(out.g,
                     _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_and_si512(_mm512_srli_epi32(rgba, 8), byte)), scale));
    _mm512_storeu_ps(out.b,
                     _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_and_si512(_mm512_srli_epi32(rgba, 16), byte)), scale));
}

} // namespace phong::soft::detail
