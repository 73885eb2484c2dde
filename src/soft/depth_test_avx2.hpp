// The 8-pixel depth test both AVX2 rasterizers (1× and the 4× samples) share: GL_LESS on
// 24-bit unorm depth, the triangle's id stored where it wins. Included only by translation
// units compiled for AVX2.
//
// Consumes: 8 pixels' interpolated z (window depth, clamped here to [0, 1] as GL does), the
//           lanes outside the triangle, and its id.
// Produces: the buffers' depth and id at `at`, updated where inside and nearer.
#pragma once

#include "soft/rasterizer.hpp"

#include <cstddef>
#include <immintrin.h>

namespace phong::soft {

inline void depthTest8(TileBuffers& b, std::size_t at, __m256 z, __m256i outside, __m256i id) {
    z = _mm256_min_ps(_mm256_max_ps(z, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
    const __m256i zq = _mm256_cvtps_epi32(_mm256_mul_ps(z, _mm256_set1_ps(16777215.0f)));
    __m256i* depth = reinterpret_cast<__m256i*>(&b.depth[at]);
    __m256i* ids = reinterpret_cast<__m256i*>(&b.id[at]);
    const __m256i d = _mm256_load_si256(depth);
    const __m256i pass = _mm256_andnot_si256(outside, _mm256_cmpgt_epi32(d, zq)); // LESS
    _mm256_store_si256(depth, _mm256_blendv_epi8(d, zq, pass));
    _mm256_store_si256(ids, _mm256_blendv_epi8(_mm256_load_si256(ids), id, pass));
}

} // namespace phong::soft
