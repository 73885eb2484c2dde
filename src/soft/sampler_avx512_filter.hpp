// The AVX-512 sampler's filtering, shared by its two files: sampler_avx512.cpp (4 quads, spans)
// and sampler_lanes_avx512.cpp (packed lanes, each at its own quad's level). Include it only
// from files compiled with the AVX-512 flags and no FMA contraction (CMakeLists.txt).
//
// Consumes: Texture levels and 16 lanes' (s, t), or their levels and weights.
// Produces: each lane's texel as RGBA8 (alpha 0), sampler_avx2.cpp's integer arithmetic lane for
//           lane, and each quad's LOD and mip pair as sampler_lod.hpp computes them.
#pragma once

#include "soft/sampler.hpp"
#include "soft/sampler_lod.hpp"
#include "soft/sampler_mip_avx512.hpp"

#if !defined(__AVX512F__) || !defined(__AVX512BW__)
#error "sampler_avx512_filter.hpp must be compiled with -mavx512f -mavx512bw"
#endif

#include <algorithm>
#include <cstdint>
#include <immintrin.h>

namespace phong::soft::detail::filter16 {

struct Axis16 {
    __m512i i0, i1, weight; // 16 × int32
};

// sampler_avx2.cpp's linearAxis, 16 lanes, each on a level of `size` texels along this axis.
[[gnu::always_inline]] inline Axis16 linearAxis(__m512 s, __m512i size, bool repeat, bool basePot) {
    const __m512i one = _mm512_set1_epi32(1), last = _mm512_sub_epi32(size, one);
    const __m512i minus128 = _mm512_set1_epi32(-128), mask255 = _mm512_set1_epi32(255);
    if (repeat && !basePot) {
        const __m512 f = _mm512_sub_ps(s, _mm512_roundscale_ps(s, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
        const __m512 scaled = _mm512_mul_ps(_mm512_mul_ps(f, _mm512_cvtepi32_ps(size)), _mm512_set1_ps(256.0f));
        const __m512i c = _mm512_add_epi32(_mm512_cvtps_epi32(scaled), minus128);
        __m512i i0 = _mm512_srai_epi32(c, 8);
        i0 = _mm512_mask_mov_epi32(i0, _mm512_cmplt_epi32_mask(i0, _mm512_setzero_si512()), last); // negative → last
        i0 = _mm512_min_epi32(i0, last);
        const __m512i i1 = _mm512_maskz_add_epi32(_mm512_cmpneq_epi32_mask(i0, last), i0, one);
        return {i0, i1, _mm512_and_si512(c, mask255)};
    }
    const __m512 scale = _mm512_cvtepi32_ps(_mm512_slli_epi32(size, 8)); // float(size << 8)
    const __m512i c = _mm512_add_epi32(_mm512_cvtps_epi32(_mm512_mul_ps(s, scale)), minus128);
    const __m512i i = _mm512_srai_epi32(c, 8), i1 = _mm512_add_epi32(i, one);
    if (repeat) return {_mm512_and_si512(i, last), _mm512_and_si512(i1, last), _mm512_and_si512(c, mask255)};
    const __m512i zero = _mm512_setzero_si512();
    return {_mm512_min_epi32(_mm512_max_epi32(i, zero), last), _mm512_min_epi32(_mm512_max_epi32(i1, zero), last),
            _mm512_and_si512(c, mask255)};
}

// sampler_avx2.cpp's lerp16, a + (((b − a)·w + 128) >> 8) on 32 × u16 lanes of 8-bit values,
// in llvmpipe's pmulhrsw form: with w7 = w·128, (d·w7 + 2^14) >> 15 = (d·w + 128) >> 8 exactly
// (the product fits: |d| ≤ 255, w7 ≤ 32640), the shift rounding down as `>>` does.
[[gnu::always_inline]] inline __m512i lerp16(__m512i a, __m512i b, __m512i w7) {
    return _mm512_add_epi16(a, _mm512_mulhrs_epi16(_mm512_sub_epi16(b, a), w7));
}

// Per-lane weights 0..255 → w·128 in u16 lanes laid out as _mm512_unpack{lo,hi}_epi8 lay out
// texels (within each 128-bit quad): lo = pixels 0, 1, hi = pixels 2, 3, each weight 4 times.
[[gnu::always_inline]] inline void broadcastWeights(__m512i w, __m512i& lo, __m512i& hi) {
    const __m512i both = _mm512_or_si512(_mm512_slli_epi32(w, 7), _mm512_slli_epi32(w, 23));
    lo = _mm512_unpacklo_epi32(both, both);
    hi = _mm512_unpackhi_epi32(both, both);
}

// Where each lane's level lies: one level's texels for all lanes (`base`), or, where the
// lanes straddle a level step (`base` null), each lane's level's address, 64 bits per lane
// (lanes 0–7 in addrLo, 8–15 in addrHi: the levels are separate allocations, which a 32-bit
// offset from one of them need not reach). Its width and height per lane.
struct LevelLanes {
    const void* base;
    __m512i width, height;
    __m512i addrLo, addrHi;
    int texels = 0; // with `base`: the level's width × height
};

inline LevelLanes oneLevel(const Image& level) {
    return {level.pixels.data(),    _mm512_set1_epi32(level.width), _mm512_set1_epi32(level.height),
            _mm512_setzero_si512(), _mm512_setzero_si512(),         level.width * level.height};
}

// The byte addresses of texels `at` (texel offsets in each lane's level), 8 lanes per vector.
inline void texelAddresses(const LevelLanes& level, __m512i at, __m512i& lo, __m512i& hi) {
    lo = _mm512_add_epi64(level.addrLo, _mm512_slli_epi64(_mm512_cvtepi32_epi64(_mm512_castsi512_si256(at)), 2));
    hi = _mm512_add_epi64(level.addrHi, _mm512_slli_epi64(_mm512_cvtepi32_epi64(_mm512_extracti64x4_epi64(at, 1)), 2));
}

// The texels at `at` of 16 lanes.
[[gnu::always_inline]] inline __m512i texels(const LevelLanes& level, __m512i at) {
    if (level.base) return _mm512_i32gather_epi32(at, level.base, 4);
    __m512i lo, hi;
    texelAddresses(level, at, lo, hi);
    return _mm512_inserti64x4(_mm512_castsi256_si512(_mm512_i64gather_epi32(lo, nullptr, 1)),
                              _mm512_i64gather_epi32(hi, nullptr, 1), 1);
}

// The texels at `at` and at + 1 of 16 lanes (each lane's two texels side by side in a row):
// two 8-lane gathers of 64 bits, half the elements of two 16-lane gathers of 32 bits.
[[gnu::always_inline]] inline void texelPairs(const LevelLanes& level, __m512i at, __m512i& left, __m512i& right) {
    __m512i lo, hi;
    if (level.base) {
        lo = _mm512_i32gather_epi64(_mm512_castsi512_si256(at), level.base, 4);
        hi = _mm512_i32gather_epi64(_mm512_extracti64x4_epi64(at, 1), level.base, 4);
    } else {
        texelAddresses(level, at, lo, hi);
        lo = _mm512_i64gather_epi64(lo, nullptr, 1);
        hi = _mm512_i64gather_epi64(hi, nullptr, 1);
    }
    left =
        _mm512_permutex2var_epi32(lo, _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30), hi);
    right =
        _mm512_permutex2var_epi32(lo, _mm512_setr_epi32(1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31), hi);
}

// texelPairs where every lane's pair lies within its pixel row's 16-texel window of one level,
// from 2 texels before lane 0's texel (the batch's first pixel row) and before lane 2's (its
// second, which may fall on another texel row): two 64-byte loads and two two-source permutes
// instead of gathers. A magnified map's span touches 1 or 2 texels a row, a minified one's up
// to ~12.
[[gnu::always_inline]] inline bool windowPairs(const LevelLanes& level, __m512i at, __m512i& left, __m512i& right) {
    if (!level.base) return false;
    const __m128i quad0 = _mm512_castsi512_si128(at);
    const int first0 = _mm_cvtsi128_si32(quad0) - 2, first1 = _mm_extract_epi32(quad0, 2) - 2;
    if (first0 < 0 || first1 < 0 || first0 > level.texels - 16 || first1 > level.texels - 16) return false;
    const __mmask16 row1 = 0xCCCC; // lane 4q + i is pixel i of quad q: i = 2, 3 on the second row
    const __m512i in = _mm512_sub_epi32(at, _mm512_mask_set1_epi32(_mm512_set1_epi32(first0), row1, first1));
    if (_mm512_cmpgt_epu32_mask(in, _mm512_set1_epi32(14))) return false;
    const auto* texels = static_cast<const std::uint32_t*>(level.base);
    const __m512i window0 = _mm512_loadu_si512(texels + first0), window1 = _mm512_loadu_si512(texels + first1);
    const __m512i pick = _mm512_mask_add_epi32(in, row1, in, _mm512_set1_epi32(16)); // 16..31: window1
    left = _mm512_permutex2var_epi32(window0, pick, window1);
    right = _mm512_permutex2var_epi32(window0, _mm512_add_epi32(pick, _mm512_set1_epi32(1)), window1);
    return true;
}

// The four texels of every lane where all of them lie in a box of 4 rows × 16 texels of one
// level from (lane 0's x − 2, lane 0's y − 1), moved inward to fit the level: 4 row loads and
// two-source permutes instead of 4 gathers. Packed lanes (fragment_stage_avx512.cpp) come from
// several quads and pixel rows, whose texels the one-row windows of windowPairs do not hold.
[[gnu::always_inline]] inline bool boxTexels(const LevelLanes& level, const Axis16& x, const Axis16& y, __m512i& v00,
                                             __m512i& v01, __m512i& v10, __m512i& v11) {
    if (!level.base) return false;
    const int width = _mm_cvtsi128_si32(_mm512_castsi512_si128(level.width));
    const int height = _mm_cvtsi128_si32(_mm512_castsi512_si128(level.height)); // one level: every lane's
    if (width < 16 || height < 4) return false;
    const int bx = std::clamp(_mm_cvtsi128_si32(_mm512_castsi512_si128(x.i0)) - 2, 0, width - 16);
    const int by = std::clamp(_mm_cvtsi128_si32(_mm512_castsi512_si128(y.i0)) - 1, 0, height - 4);
    const __m512i dx = _mm512_sub_epi32(x.i0, _mm512_set1_epi32(bx)),
                  dy = _mm512_sub_epi32(y.i0, _mm512_set1_epi32(by));
    // dx ≤ 14 and dy ≤ 2 (unsigned: negative fails too), and the second row is the next one
    if (_mm512_cmpgt_epu32_mask(dx, _mm512_set1_epi32(14)) | _mm512_cmpgt_epu32_mask(dy, _mm512_set1_epi32(2)) |
        _mm512_cmpneq_epi32_mask(y.i1, _mm512_add_epi32(y.i0, _mm512_set1_epi32(1))))
        return false;
    const auto* texels = static_cast<const std::uint32_t*>(level.base) + std::size_t(by) * std::size_t(width) + bx;
    const __m512i r0 = _mm512_loadu_si512(texels), r1 = _mm512_loadu_si512(texels + width);
    const __m512i r2 = _mm512_loadu_si512(texels + 2 * width), r3 = _mm512_loadu_si512(texels + 3 * width);
    auto pick = [&](__m512i at) { // entry `at` of the 64 (row · 16 + column)
        const __mmask16 lower = _mm512_testn_epi32_mask(at, _mm512_set1_epi32(32));
        return _mm512_mask_blend_epi32(lower, _mm512_permutex2var_epi32(r2, at, r3),
                                       _mm512_permutex2var_epi32(r0, at, r1));
    };
    const __m512i at = _mm512_add_epi32(_mm512_slli_epi32(dy, 4), dx), one = _mm512_set1_epi32(1);
    const __m512i below = _mm512_add_epi32(at, _mm512_set1_epi32(16));
    v00 = pick(at), v01 = pick(_mm512_add_epi32(at, one));
    v10 = pick(below), v11 = pick(_mm512_add_epi32(below, one));
    return true;
}

// Bilinear filtering of 16 pixels: 8-bit RGBA in u16 lanes (lo, hi as above).
// `Packed`: the lanes come from several quads (packed lanes), whose texels a box may hold where
// the windows do not; a span's lanes are two pixel rows, whose box would fail where they do.
template <bool Packed>
[[gnu::always_inline]] inline void bilinear(const LevelLanes& level, const Axis16& x, const Axis16& y, __m512i& lo,
                                            __m512i& hi) {
    const __m512i row0 = _mm512_mullo_epi32(y.i0, level.width), row1 = _mm512_mullo_epi32(y.i1, level.width);
    __m512i v00, v01, v10, v11;
    if (_mm512_cmpeq_epi32_mask(x.i1, _mm512_add_epi32(x.i0, _mm512_set1_epi32(1))) == 0xFFFF) {
        const __m512i at0 = _mm512_add_epi32(row0, x.i0), at1 = _mm512_add_epi32(row1, x.i0);
        if (!windowPairs(level, at0, v00, v01) || !windowPairs(level, at1, v10, v11)) {
            if (!Packed || !boxTexels(level, x, y, v00, v01, v10, v11)) {
                texelPairs(level, at0, v00, v01);
                texelPairs(level, at1, v10, v11);
            }
        }
    } else { // a lane wraps or clamps at the level's edge
        v00 = texels(level, _mm512_add_epi32(row0, x.i0));
        v01 = texels(level, _mm512_add_epi32(row0, x.i1));
        v10 = texels(level, _mm512_add_epi32(row1, x.i0));
        v11 = texels(level, _mm512_add_epi32(row1, x.i1));
    }
    __m512i wxLo, wxHi, wyLo, wyHi;
    broadcastWeights(x.weight, wxLo, wxHi);
    broadcastWeights(y.weight, wyLo, wyHi);
    const __m512i zero = _mm512_setzero_si512();
    // Across (s) on both rows, then down (t): lp_build_lerp_2d, the same steps as the 4- and
    // 8-lane samplers' (sampler_simd.cpp, sampler_avx2.cpp), each written for its register width.
    const __m512i topLo = lerp16(_mm512_unpacklo_epi8(v00, zero), _mm512_unpacklo_epi8(v01, zero), wxLo);
    const __m512i topHi = lerp16(_mm512_unpackhi_epi8(v00, zero), _mm512_unpackhi_epi8(v01, zero), wxHi);
    const __m512i botLo = lerp16(_mm512_unpacklo_epi8(v10, zero), _mm512_unpacklo_epi8(v11, zero), wxLo);
    const __m512i botHi = lerp16(_mm512_unpackhi_epi8(v10, zero), _mm512_unpackhi_epi8(v11, zero), wxHi);
    lo = lerp16(topLo, botLo, wyLo);
    hi = lerp16(topHi, botHi, wyHi);
}

template <bool Packed>
[[gnu::always_inline]] inline void bilinear(const Texture& texture, const LevelLanes& level, __m512 s, __m512 t,
                                            __m512i& lo, __m512i& hi) {
    const bool repeat = texture.wrap == Wrap::Repeat;
    const Axis16 x = linearAxis(s, level.width, repeat, lod::isPowerOfTwo(texture.width()));
    const Axis16 y = linearAxis(t, level.height, repeat, lod::isPowerOfTwo(texture.height()));
    bilinear<Packed>(level, x, y, lo, hi);
}

// Each lane's level (0 to 15) → its LevelLanes, from tables of every level's address and size.
inline LevelLanes levelsAt(const Texture& texture, __m512i level) {
    alignas(64) std::uint64_t address[16] = {};
    alignas(64) std::int32_t width[16] = {}, height[16] = {};
    for (std::size_t l = 0; l < texture.levels.size(); ++l) {
        const Image& image = texture.levels[l];
        address[l] = reinterpret_cast<std::uintptr_t>(image.pixels.data());
        width[l] = image.width, height[l] = image.height;
    }
    const __m512i a0 = _mm512_load_si512(address), a1 = _mm512_load_si512(address + 8);
    return {nullptr, _mm512_permutexvar_epi32(level, _mm512_load_si512(width)),
            _mm512_permutexvar_epi32(level, _mm512_load_si512(height)),
            _mm512_permutex2var_epi64(a0, _mm512_cvtepi32_epi64(_mm512_castsi512_si256(level)), a1),
            _mm512_permutex2var_epi64(a0, _mm512_cvtepi32_epi64(_mm512_extracti64x4_epi64(level, 1)), a1)};
}

// Level 0 (level1 unused), or level0 and level1 blended by `weight`: RGBA8 per 32-bit lane
// (pixels 0..3 of each quad in order). The LevelLanes are built in place, never copied: a copy
// reloads their scalar `base` within a vector, which stalls store forwarding. `PerLane`: the
// weight may differ within a quad's 4 lanes (packed lanes, each from its own quad), else it is
// the quad's in all four.
template <bool PerLane = false>
[[gnu::always_inline]] inline __m512i filterLevels(const Texture& texture, const LevelLanes& level0,
                                                   const LevelLanes& level1, __m512i weight, __m512 s16, __m512 t16) {
    __m512i lo, hi;
    bilinear<PerLane>(texture, level0, s16, t16, lo, hi);
    if (_mm512_test_epi32_mask(weight, weight)) {
        // lp_build_sample_mipmap's level blend; a quad of weight 0 keeps its level-0 value
        // (a + ((b − a)·0 + 128) >> 8 = a), as the AVX2 sampler, which skips the blend then.
        __m512i lo1, hi1;
        bilinear<PerLane>(texture, level1, s16, t16, lo1, hi1);
        if constexpr (PerLane) {
            __m512i wLo, wHi;
            broadcastWeights(weight, wLo, wHi);
            lo = lerp16(lo, lo1, wLo);
            hi = lerp16(hi, hi1, wHi);
        } else {
            const __m512i w7 = _mm512_or_si512(_mm512_slli_epi32(weight, 7), _mm512_slli_epi32(weight, 23));
            lo = lerp16(lo, lo1, w7);
            hi = lerp16(hi, hi1, w7);
        }
    }
    return _mm512_packus_epi16(lo, hi);
}

// Whether packedTexels' vector pass can serve this texture at all (not Nearest, a level 0).
inline bool vectorFilter(const Texture& texture) {
    return texture.filter != Filter::Nearest && !texture.levels.empty() && !texture.levels[0].empty();
}

// packedTexels of a trilinear texture whose quads' levels are `mip`.
template <bool PerLane = false>
[[gnu::always_inline]] inline bool trilinearTexels(const Texture& texture, const MipLanes& mip, __m512 s16, __m512 t16,
                                                   __m512i& rgba) {
    const int first = _mm_cvtsi128_si32(_mm512_castsi512_si128(mip.level0));
    const int last = int(texture.levels.size()) - 1;
    // A quad of weight > 0 blends level0 with level0 + 1; the others use level0 alone (the
    // blend with weight 0 is the identity, so level0 + 1, or the last level, serves them).
    if (!_mm512_cmpneq_epi32_mask(mip.level0, _mm512_set1_epi32(first))) {
        rgba = filterLevels<PerLane>(texture, oneLevel(texture.levels[std::size_t(first)]),
                                     oneLevel(texture.levels[std::size_t(std::min(first + 1, last))]), mip.weight, s16,
                                     t16);
        return true;
    }
    if (last >= 16) return false;
    // The quads straddle a level step: each lane on its own level.
    const __m512i next = _mm512_min_epi32(_mm512_add_epi32(mip.level0, _mm512_set1_epi32(1)), _mm512_set1_epi32(last));
    rgba = filterLevels<PerLane>(texture, levelsAt(texture, mip.level0), levelsAt(texture, next), mip.weight, s16, t16);
    return true;
}

// Channel `shift` of every lane, v · (1/255).
inline __m512 channel(__m512i rgba, unsigned shift) {
    const __m512i byte = _mm512_and_si512(_mm512_srli_epi32(rgba, shift), _mm512_set1_epi32(255));
    return _mm512_mul_ps(_mm512_cvtepi32_ps(byte), _mm512_set1_ps(static_cast<float>(1.0 / 255.0)));
}

// Texels' RGB8 with alpha 255.
inline void storeRgba8(__m512i rgba, std::uint32_t out[16]) {
    _mm512_storeu_si512(out, _mm512_or_si512(rgba, _mm512_set1_epi32(std::int32_t(0xFF000000u))));
}

} // namespace phong::soft::detail::filter16
