// Sampler, the per-quad part: the LOD and the mip pair, as sampler.cpp describes them.
// Inline with internal linkage, so that each sampler translation unit (sampler.cpp, the SSE2
// sampler_simd.cpp, the AVX2 sampler_avx2.cpp) gets its own copy compiled for its ISA: called
// through sampler.hpp's quadLod and mipBlend, the 12-byte MipBlend came back through a store
// and a wider reload (a store-forwarding stall that cost more than the arithmetic).
//
// Include it only from those files: none is compiled with FMA contraction, which would round
// rho² differently from llvmpipe.
#pragma once

#include "soft/sampler.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace phong::soft::lod {

namespace {

// Level 0's power-of-two sides choose llvmpipe's REPEAT path for every level (sampler.cpp).
inline bool isPowerOfTwo(int n) { return n > 0 && (n & (n - 1)) == 0; }

// x86 cvttps2dq: truncation, NaN and out-of-range → INT_MIN.
inline std::int32_t truncToInt(float x) {
    if (!(x >= -2147483648.0f && x < 2147483648.0f)) return INT32_MIN;
    return static_cast<std::int32_t>(x);
}

// std::floor without its libm call (x86-64's baseline has no roundss): every float of
// magnitude ≥ 2^23, Inf and NaN is already integral and passes through; the rest truncate and
// step down when truncation rounded up. Equal to std::floor except that −0 gives +0, which
// no caller can tell apart (mipBlend only subtracts and truncates it).
inline float floorFast(float x) {
    if (!(std::fabs(x) < 8388608.0f)) return x;
    const float t = static_cast<float>(static_cast<std::int32_t>(x));
    return t > x ? t - 1.0f : t;
}

// Two's-complement add, as the SIMD lanes do it (INT_MIN − 128 wraps instead of being UB).
inline std::int32_t wrapAdd(std::int32_t a, std::int32_t b) {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) + static_cast<std::uint32_t>(b));
}

// lp_build_fast_log2: (exponent − 1) + mantissa, from the float's bits.
inline float fastLog2(float x) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
    const int exponent = static_cast<int>((bits >> 23) & 0xffu) - 127 - 1;
    const float mantissa = std::bit_cast<float>((bits & 0x007fffffu) | 0x3f800000u);
    return static_cast<float>(exponent) + mantissa;
}

inline float quadLod(const Texture& texture, const QuadCoords& q) {
    const float w = static_cast<float>(texture.width());
    const float h = static_cast<float>(texture.height());
    // lp_build_packed_ddx_ddy_twocoord order, then × (w, w, h, h), squared, summed per axis.
    const float sx = w * (q.s[1] - q.s[0]), sy = w * (q.s[2] - q.s[0]);
    const float tx = h * (q.t[1] - q.t[0]), ty = h * (q.t[2] - q.t[0]);
    const float rhoX = sx * sx + tx * tx;
    const float rhoY = sy * sy + ty * ty;
    const float rho2 = rhoX > rhoY ? rhoX : rhoY; // maxps(rhoX, rhoY): NaN → rhoY
    return 0.5f * fastLog2(rho2);
}

inline MipBlend mipBlend(float lod, int levelCount) {
    const int last = std::max(levelCount - 1, 0);
    const float floorLod = floorFast(lod); // once per quad: the libm call showed in profiles
    float frac = lod - floorLod;
    int level0 = truncToInt(floorLod);
    int level1 = wrapAdd(level0, 1);
    if (level0 < 0) level0 = level1 = 0, frac = 0.0f;
    if (level0 >= last) level0 = level1 = last, frac = 0.0f;
    const int weight = std::clamp(truncToInt(frac * 256.0f), 0, 255); // NaN lod → INT_MIN → 0
    return {level0, level1, weight};
}

} // namespace

} // namespace phong::soft::lod
