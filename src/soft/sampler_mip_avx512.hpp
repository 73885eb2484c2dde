// The sampler's LOD for 4 quads with AVX-512 (lod::quadLod and lod::mipBlend), inline, for the
// sampler's files and for the fragment stage's packed lanes (fragment_stage_avx512.cpp), which
// is compiled with FMA contraction: every product that an add or subtract takes goes through
// unfused(), so that no compiler fuses it and every file gets llvmpipe's unfused LOD bit for bit.
//
// Consumes: a Texture's size and level count, 4 quads' (s, t) (quad q in lanes 4q..4q+3).
// Produces: each quad's mip level and 8-bit blend weight in its 4 lanes.
#pragma once

#include <phong/texture.hpp>

#if !defined(__AVX512F__)
#error "sampler_mip_avx512.hpp must be compiled with -mavx512f"
#endif

#include <algorithm>
#include <cstdint>
#include <immintrin.h>

namespace phong::soft::detail::filter16 {

// x as it is: a product kept from being fused into the add or subtract that takes it.
[[gnu::always_inline]] inline __m512 unfused(__m512 x) {
    asm("" : "+v"(x));
    return x;
}

// lod::quadLod and lod::mipBlend (sampler_lod.hpp) for 4 quads, every lane of a quad
// holding its quad's result: the same float operations, unfused, in the same order, so each
// quad's level and weight are exactly the scalar ones. floor by roundps equals floorFast
// (which only differs for −0, where the level and weight come out the same).
struct MipLanes {
    __m512i level0, weight;
};

[[gnu::always_inline]] inline MipLanes mipLanes(const Texture& texture, __m512 s, __m512 t) {
    const __m512 w = _mm512_set1_ps(float(texture.width())), h = _mm512_set1_ps(float(texture.height()));
    const __m512 s0 = _mm512_permute_ps(s, 0x00), s1 = _mm512_permute_ps(s, 0x55), s2 = _mm512_permute_ps(s, 0xAA);
    const __m512 t0 = _mm512_permute_ps(t, 0x00), t1 = _mm512_permute_ps(t, 0x55), t2 = _mm512_permute_ps(t, 0xAA);
    const __m512 sx = _mm512_mul_ps(w, _mm512_sub_ps(s1, s0)), sy = _mm512_mul_ps(w, _mm512_sub_ps(s2, s0));
    const __m512 tx = _mm512_mul_ps(h, _mm512_sub_ps(t1, t0)), ty = _mm512_mul_ps(h, _mm512_sub_ps(t2, t0));
    const __m512 rhoX = _mm512_add_ps(unfused(_mm512_mul_ps(sx, sx)), unfused(_mm512_mul_ps(tx, tx)));
    const __m512 rhoY = _mm512_add_ps(unfused(_mm512_mul_ps(sy, sy)), unfused(_mm512_mul_ps(ty, ty)));
    const __m512 rho = _mm512_max_ps(rhoX, rhoY); // rhoX > rhoY ? rhoX : rhoY
    // Magnified everywhere (ρ < 1, so lod < 0): level 0 and no blend for every quad, the result
    // the steps below reach by clamping, without them.
    if (_mm512_cmp_ps_mask(rho, _mm512_set1_ps(1.0f), _CMP_LT_OQ) == 0xFFFF)
        return {_mm512_setzero_si512(), _mm512_setzero_si512()};
    const __m512i bits = _mm512_castps_si512(rho);
    const __m512i exponent = _mm512_sub_epi32(_mm512_and_si512(_mm512_srli_epi32(bits, 23), _mm512_set1_epi32(0xff)),
                                              _mm512_set1_epi32(128));
    const __m512 mantissa = _mm512_castsi512_ps(
        _mm512_or_si512(_mm512_and_si512(bits, _mm512_set1_epi32(0x007fffff)), _mm512_set1_epi32(0x3f800000)));
    const __m512 lod =
        unfused(_mm512_mul_ps(_mm512_set1_ps(0.5f), _mm512_add_ps(_mm512_cvtepi32_ps(exponent), mantissa)));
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

// mipLanes where the texture is trilinear; elsewhere level 0 and no blend for every quad.
[[gnu::always_inline]] inline MipLanes quadMipLanes(const Texture& texture, __m512 s, __m512 t) {
    if (texture.filter != Filter::Trilinear) return {_mm512_setzero_si512(), _mm512_setzero_si512()};
    return mipLanes(texture, s, t);
}

} // namespace phong::soft::detail::filter16
