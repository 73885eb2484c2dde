// Four-wide float math for the fragment stage: one lane per pixel of a 2×2 quad, the way a
// GPU (and llvmpipe) runs the fragment shader. F4 is SSE's __m128, which GCC and Clang let
// us write with + − × ÷ as GLSL does; V3 is a vec3 of quads. Every operation rounds as the
// scalar float code in phong.hpp does, in the same order, except pow (see powPositive).
#pragma once

#include <immintrin.h>

#include <glm/glm.hpp>

namespace phong::soft::simd {

using F4 = __m128;
using I4 = __m128i;

inline F4 splat(float x) { return _mm_set1_ps(x); }
inline F4 max(F4 a, F4 b) { return _mm_max_ps(a, b); }
inline F4 min(F4 a, F4 b) { return _mm_min_ps(a, b); }
inline F4 sqrt(F4 a) { return _mm_sqrt_ps(a); }
inline F4 clamp(F4 x, float lo, float hi) { return min(max(x, splat(lo)), splat(hi)); }
// mask ? a : b, mask lanes all ones or all zeros.
inline F4 select(F4 mask, F4 a, F4 b) { return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b)); }

struct V3 {
    F4 x, y, z;
};

inline V3 splat(glm::vec3 v) { return {splat(v.x), splat(v.y), splat(v.z)}; }
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator-(V3 a) { return {-a.x, -a.y, -a.z}; }
inline V3 operator*(V3 a, V3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline V3 operator*(F4 s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline V3 operator*(V3 a, F4 s) { return {a.x * s, a.y * s, a.z * s}; }
inline V3 operator/(V3 a, F4 s) { return {a.x / s, a.y / s, a.z / s}; }
inline V3& operator+=(V3& a, V3 b) { return a = a + b; }
inline V3 select(F4 mask, V3 a, V3 b) { return {select(mask, a.x, b.x), select(mask, a.y, b.y), select(mask, a.z, b.z)}; }

// glm::dot: (x·x + y·y) + z·z.
inline F4 dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline F4 length(V3 v) { return sqrt(dot(v, v)); }
// glm::normalize: v · inversesqrt(dot(v, v)), inversesqrt(x) = 1 / sqrt(x).
inline V3 normalize(V3 v) { return v * (splat(1.0f) / sqrt(dot(v, v))); }

// log2 of positive normal floats: exponent + atanh series on the mantissa folded into
// [√½, √2), absolute error < 2e-8.
inline F4 log2Positive(F4 x) {
    I4 bits = _mm_castps_si128(x);
    I4 exponent = _mm_sub_epi32(_mm_srli_epi32(bits, 23), _mm_set1_epi32(127));
    F4 m = _mm_castsi128_ps(_mm_or_si128(_mm_and_si128(bits, _mm_set1_epi32(0x007FFFFF)), _mm_set1_epi32(0x3F800000)));
    F4 big = _mm_cmpgt_ps(m, splat(1.41421356f));
    m = select(big, m * 0.5f, m);
    F4 e = _mm_cvtepi32_ps(exponent) + _mm_and_ps(big, splat(1.0f));
    F4 t = (m - 1.0f) / (m + 1.0f);
    F4 t2 = t * t;
    // 2/(k·ln 2) for k = 1, 3, 5, 7, 9: log2(m) = (2/ln 2)·atanh(t).
    F4 p = splat(0.32059850f);
    p = p * t2 + 0.41219807f;
    p = p * t2 + 0.57707801f;
    p = p * t2 + 0.96179669f;
    p = p * t2 + 2.88539008f;
    return e + p * t;
}

// 2^y for y ≥ −126: 2^round(y) times a degree-7 Taylor polynomial on [−½, ½], relative error < 1e-7.
inline F4 exp2(F4 y) {
    y = max(y, splat(-126.0f));
    I4 i = _mm_cvtps_epi32(y);
    F4 f = y - _mm_cvtepi32_ps(i);
    F4 p = splat(1.5252734e-5f); // ln2^7 / 7!
    p = p * f + 1.5403530e-4f;   // ln2^6 / 6!
    p = p * f + 1.3333558e-3f;
    p = p * f + 9.6181291e-3f;
    p = p * f + 5.5504109e-2f;
    p = p * f + 0.24022651f;
    p = p * f + 0.69314718f;
    p = p * f + 1.0f;
    F4 scale = _mm_castsi128_ps(_mm_slli_epi32(_mm_add_epi32(i, _mm_set1_epi32(127)), 23));
    return p * scale;
}

// x^sh for x ≥ 0 and sh > 0, as GLSL's pow: exp2(sh·log2 x), 0 where x = 0. Relative error
// about 1e-7·(1 + sh·|log2 x|): below what an 8-bit channel can show.
inline F4 powPositive(F4 x, float sh) {
    F4 positive = _mm_cmpgt_ps(x, splat(1.17549435e-38f));
    F4 r = exp2(log2Positive(max(x, splat(1.17549435e-38f))) * sh);
    return _mm_and_ps(positive, r);
}

} // namespace phong::soft::simd
