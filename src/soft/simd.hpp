// Float math for the fragment stage, one lane per pixel of a 2×2 quad, the way a GPU (and
// llvmpipe) runs the fragment shader. F4 is SSE's __m128 (one quad); where this header is
// compiled with AVX2 and FMA (fragment_stage_avx2.cpp), F8 is __m256 (two quads); where it is
// compiled with AVX-512 (fragment_stage_avx512.cpp), F16 is __m512 (four quads). GCC and
// Clang let us write all three with + − × ÷ as GLSL does; Vec3<F> is a vec3 of lanes.
//
// [SECTION] per-width primitives (one line each, F4 then F8)
// [SECTION] the math written once, as templates over F: dot, normalize, log2, exp2, pow
//
// Every operation rounds as the scalar float code in phong.hpp does, in the same order, except
// pow (see powPositive) — and, in the AVX2 build, a·b + c, which the compiler fuses (FMA):
// identical across thread counts, not across ISAs; both stay within the gl tolerance. The
// AVX-512 build fuses exactly where the AVX2 build does (the same expressions, contracted
// before vector width matters), so F16 lanes equal F8 lanes bit for bit.
//
// The inline namespace is named after the ISA this header is compiled for, so the SSE2 and
// the AVX2 translation units never share (and the linker never mixes) one of these functions.
#pragma once

#include <immintrin.h>

#include <array>
#include <bit>
#include <cstdint>

#include <glm/glm.hpp>

#if defined(__AVX512F__) && defined(__AVX512DQ__) && defined(__AVX512BW__) && defined(__AVX512VL__) && \
    defined(__FMA__)
#define PHONG_SIMD_AVX2 1
#define PHONG_SIMD_AVX512 1
#define PHONG_SIMD_ISA avx512
#elif defined(__AVX2__) && defined(__FMA__)
#define PHONG_SIMD_AVX2 1
#define PHONG_SIMD_ISA avx2
#else
#define PHONG_SIMD_ISA sse2
#endif

// For the fragment shader's parts whose Vec3 arguments would otherwise go through the stack.
#define PHONG_ALWAYS_INLINE inline __attribute__((always_inline))

namespace phong::soft::simd {

// The GCC vector types behind __m128 and __m256 without their may_alias attribute, which
// templates would drop with a warning; the intrinsics take and return them unchanged.
typedef float F4 __attribute__((vector_size(16)));
typedef long long I4 __attribute__((vector_size(16)));
#if defined(PHONG_SIMD_AVX2)
typedef float F8 __attribute__((vector_size(32)));
typedef long long I8 __attribute__((vector_size(32)));
#endif
#if defined(PHONG_SIMD_AVX512)
typedef float F16 __attribute__((vector_size(64)));
typedef long long I16 __attribute__((vector_size(64)));
#endif

inline namespace PHONG_SIMD_ISA {

// [SECTION] per-width primitives

inline F4 broadcast(float x, F4) { return _mm_set1_ps(x); }
inline F4 splat(float x) { return _mm_set1_ps(x); }
inline F4 max(F4 a, F4 b) { return _mm_max_ps(a, b); }
inline F4 min(F4 a, F4 b) { return _mm_min_ps(a, b); }
inline F4 sqrt(F4 a) { return _mm_sqrt_ps(a); }
inline F4 greater(F4 a, F4 b) { return _mm_cmpgt_ps(a, b); }
inline F4 maskAnd(F4 mask, F4 a) { return _mm_and_ps(mask, a); }
// mask ? a : b, mask lanes all ones or all zeros.
inline F4 select(F4 mask, F4 a, F4 b) { return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b)); }
inline F4 load(const float* p, F4) { return _mm_loadu_ps(p); }
inline void store(float* p, F4 v) { _mm_storeu_ps(p, v); }
inline I4 bitsOf(F4 x) { return _mm_castps_si128(x); }
inline F4 floatOf(I4 x) { return _mm_castsi128_ps(x); }
inline I4 splatInt(int x, F4) { return _mm_set1_epi32(x); }
inline I4 add(I4 a, I4 b) { return _mm_add_epi32(a, b); }
inline I4 sub(I4 a, I4 b) { return _mm_sub_epi32(a, b); }
inline I4 bitAnd(I4 a, I4 b) { return _mm_and_si128(a, b); }
inline I4 bitOr(I4 a, I4 b) { return _mm_or_si128(a, b); }
inline I4 shiftRight(I4 a, int n) { return _mm_srli_epi32(a, n); }
inline I4 shiftLeft(I4 a, int n) { return _mm_slli_epi32(a, n); }
inline F4 toFloat(I4 a) { return _mm_cvtepi32_ps(a); }
inline I4 roundToInt(F4 a) { return _mm_cvtps_epi32(a); } // to nearest even
// Lane q of v (one value per quad) → quad q's 4 lanes, in registers: a store of values
// written one by one and a vector reload of them stalls store forwarding.
inline F4 perQuadLanes(F4 v, F4) { return _mm_shuffle_ps(v, v, 0); }

#if defined(PHONG_SIMD_AVX2)
inline F8 broadcast(float x, F8) { return _mm256_set1_ps(x); }
inline F8 max(F8 a, F8 b) { return _mm256_max_ps(a, b); }
inline F8 min(F8 a, F8 b) { return _mm256_min_ps(a, b); }
inline F8 sqrt(F8 a) { return _mm256_sqrt_ps(a); }
inline F8 greater(F8 a, F8 b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
inline F8 maskAnd(F8 mask, F8 a) { return _mm256_and_ps(mask, a); }
inline F8 select(F8 mask, F8 a, F8 b) { return _mm256_blendv_ps(b, a, mask); }
inline F8 load(const float* p, F8) { return _mm256_loadu_ps(p); }
inline void store(float* p, F8 v) { _mm256_storeu_ps(p, v); }
inline I8 bitsOf(F8 x) { return _mm256_castps_si256(x); }
inline F8 floatOf(I8 x) { return _mm256_castsi256_ps(x); }
inline I8 splatInt(int x, F8) { return _mm256_set1_epi32(x); }
inline I8 add(I8 a, I8 b) { return _mm256_add_epi32(a, b); }
inline I8 sub(I8 a, I8 b) { return _mm256_sub_epi32(a, b); }
inline I8 bitAnd(I8 a, I8 b) { return _mm256_and_si256(a, b); }
inline I8 bitOr(I8 a, I8 b) { return _mm256_or_si256(a, b); }
inline I8 shiftRight(I8 a, int n) { return _mm256_srli_epi32(a, n); }
inline I8 shiftLeft(I8 a, int n) { return _mm256_slli_epi32(a, n); }
inline F8 toFloat(I8 a) { return _mm256_cvtepi32_ps(a); }
inline I8 roundToInt(F8 a) { return _mm256_cvtps_epi32(a); }
inline F8 perQuadLanes(F4 v, F8) { return _mm256_setr_m128(_mm_shuffle_ps(v, v, 0x00), _mm_shuffle_ps(v, v, 0x55)); }
#endif

#if defined(PHONG_SIMD_AVX512)
// Masks as all-ones lanes, as F4 and F8 have them, so that the templates below stay one code.
inline F16 maskOf(__mmask16 m) { return _mm512_castsi512_ps(_mm512_movm_epi32(m)); }
inline __mmask16 maskBits(F16 m) { return _mm512_movepi32_mask(_mm512_castps_si512(m)); }
inline F16 broadcast(float x, F16) { return _mm512_set1_ps(x); }
inline F16 max(F16 a, F16 b) { return _mm512_max_ps(a, b); }
inline F16 min(F16 a, F16 b) { return _mm512_min_ps(a, b); }
inline F16 sqrt(F16 a) { return _mm512_sqrt_ps(a); }
inline F16 greater(F16 a, F16 b) { return maskOf(_mm512_cmp_ps_mask(a, b, _CMP_GT_OQ)); }
inline F16 maskAnd(F16 mask, F16 a) { return _mm512_and_ps(mask, a); }
inline F16 select(F16 mask, F16 a, F16 b) { return _mm512_mask_blend_ps(maskBits(mask), b, a); }
inline F16 load(const float* p, F16) { return _mm512_loadu_ps(p); }
inline void store(float* p, F16 v) { _mm512_storeu_ps(p, v); }
inline I16 bitsOf(F16 x) { return _mm512_castps_si512(x); }
inline F16 floatOf(I16 x) { return _mm512_castsi512_ps(x); }
inline I16 splatInt(int x, F16) { return _mm512_set1_epi32(x); }
inline I16 add(I16 a, I16 b) { return _mm512_add_epi32(a, b); }
inline I16 sub(I16 a, I16 b) { return _mm512_sub_epi32(a, b); }
inline I16 bitAnd(I16 a, I16 b) { return _mm512_and_si512(a, b); }
inline I16 bitOr(I16 a, I16 b) { return _mm512_or_si512(a, b); }
inline I16 shiftRight(I16 a, int n) { return _mm512_srli_epi32(a, unsigned(n)); }
inline I16 shiftLeft(I16 a, int n) { return _mm512_slli_epi32(a, unsigned(n)); }
inline F16 toFloat(I16 a) { return _mm512_cvtepi32_ps(a); }
inline I16 roundToInt(F16 a) { return _mm512_cvtps_epi32(a); }
inline F16 perQuadLanes(F4 v, F16) {
    return _mm512_permutexvar_ps(_mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3),
                                 _mm512_castps128_ps512(v));
}
#endif

// [SECTION] the math written once

// Quads per vector: 1 for F4, 2 for F8, 4 for F16.
template <class F> inline constexpr int kQuads = int(sizeof(F) / sizeof(F4));

template <class F> inline F lanes(float x) { return broadcast(x, F{}); }
template <class F> inline F clamp(F x, float lo, float hi) { return min(max(x, lanes<F>(lo)), lanes<F>(hi)); }

template <class F> struct Vec3 {
    F x, y, z;
};
using V3 = Vec3<F4>;

template <class F> inline Vec3<F> lanes3(glm::vec3 v) { return {lanes<F>(v.x), lanes<F>(v.y), lanes<F>(v.z)}; }
inline V3 splat(glm::vec3 v) { return lanes3<F4>(v); }
template <class F> inline Vec3<F> operator+(Vec3<F> a, Vec3<F> b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class F> inline Vec3<F> operator-(Vec3<F> a, Vec3<F> b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class F> inline Vec3<F> operator-(Vec3<F> a) { return {-a.x, -a.y, -a.z}; }
template <class F> inline Vec3<F> operator*(Vec3<F> a, Vec3<F> b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
template <class F> inline Vec3<F> operator*(F s, Vec3<F> a) { return {s * a.x, s * a.y, s * a.z}; }
template <class F> inline Vec3<F> operator*(Vec3<F> a, F s) { return {a.x * s, a.y * s, a.z * s}; }
template <class F> inline Vec3<F> operator/(Vec3<F> a, F s) { return {a.x / s, a.y / s, a.z / s}; }
template <class F> inline Vec3<F>& operator+=(Vec3<F>& a, Vec3<F> b) { return a = a + b; }
template <class F> inline Vec3<F> select(F mask, Vec3<F> a, Vec3<F> b) {
    return {select(mask, a.x, b.x), select(mask, a.y, b.y), select(mask, a.z, b.z)};
}

// x, which the compiler must take as unknown: no a·b + c contracts across it (where a value
// once went through memory between two functions, this keeps their rounding as it was).
template <class F> inline F opaque(F x) {
    asm("" : "+v"(x));
    return x;
}
template <class F> inline Vec3<F> opaque(Vec3<F> v) { return {opaque(v.x), opaque(v.y), opaque(v.z)}; }

// glm::dot: (x·x + y·y) + z·z.
template <class F> inline F dot(Vec3<F> a, Vec3<F> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class F> inline F length(Vec3<F> v) { return sqrt(dot(v, v)); }
// glm::normalize: v · inversesqrt(dot(v, v)), inversesqrt(x) = 1 / sqrt(x).
template <class F> inline Vec3<F> normalize(Vec3<F> v) { return v * (lanes<F>(1.0f) / sqrt(dot(v, v))); }

// log2 of positive normal floats: exponent + atanh series on the mantissa folded into
// [√½, √2), absolute error < 2e-8.
template <class F> inline F log2Positive(F x) {
    auto bits = bitsOf(x);
    auto exponent = sub(shiftRight(bits, 23), splatInt(127, F{}));
    F m = floatOf(bitOr(bitAnd(bits, splatInt(0x007FFFFF, F{})), splatInt(0x3F800000, F{})));
    F big = greater(m, lanes<F>(1.41421356f));
    m = select(big, m * 0.5f, m);
    F e = toFloat(exponent) + maskAnd(big, lanes<F>(1.0f));
    F t = (m - 1.0f) / (m + 1.0f);
    F t2 = t * t;
    // 2/(k·ln 2) for k = 1, 3, 5, 7, 9: log2(m) = (2/ln 2)·atanh(t).
    F p = lanes<F>(0.32059850f);
    p = p * t2 + 0.41219807f;
    p = p * t2 + 0.57707801f;
    p = p * t2 + 0.96179669f;
    p = p * t2 + 2.88539008f;
    return e + p * t;
}

// 2^y for y ≥ −126: 2^round(y) times a degree-7 Taylor polynomial on [−½, ½], relative error < 1e-7.
template <class F> inline F exp2(F y) {
    y = max(y, lanes<F>(-126.0f));
    auto i = roundToInt(y);
    F f = y - toFloat(i);
    F p = lanes<F>(1.5252734e-5f); // ln2^7 / 7!
    p = p * f + 1.5403530e-4f;     // ln2^6 / 6!
    p = p * f + 1.3333558e-3f;
    p = p * f + 9.6181291e-3f;
    p = p * f + 5.5504109e-2f;
    p = p * f + 0.24022651f;
    p = p * f + 0.69314718f;
    p = p * f + 1.0f;
    F scale = floatOf(shiftLeft(add(i, splatInt(127, F{})), 23));
    return p * scale;
}

// The largest whole shininess powPositive raises by multiplications (x^255, the most, takes 14).
// x^n so made is within n − 1 roundings of the truth (relative error ≤ (n − 1)·2⁻²⁴: 1.5e-5 at
// 256, where exp2∘log2 is off by 2.6e-5 at x = ½).
inline constexpr float kMaxWholeExponent = 256.0f;

// Whether sh is a whole number 1..kMaxWholeExponent (the default 3, most MTL files' Ns).
inline bool wholeExponent(float sh) { return sh >= 1.0f && sh <= kMaxWholeExponent && float(int(sh)) == sh; }

// x^n for a whole n ≥ 1: square and multiply from n's highest bit down (x³ = x·x·x, x^10 =
// ((x²)²·x)²), the same products in the same order in every build.
template <class F> constexpr F powWhole(F x, unsigned n) {
    F r = x;
    for (int bit = 30 - __builtin_clz(n); bit >= 0; --bit) {
        r = r * r;
        if ((n >> bit) & 1u) r = r * x;
    }
    return r;
}

// The least result powPositive gives a lane above 0: 2⁻¹⁰⁰, so that neither pow's products nor
// the specular term's (× the light's and the surface's colours) make denormal floats, which
// cost this CPU a slow path per operation (a full-frame lit plane at sh = 128, where most
// lanes' x^128 underflowed: 6.4 ms against 5.3 at sh = 3). Below 2⁻¹⁰⁰ nothing shows in an
// 8-bit channel.
inline constexpr float kPowFloor = 7.88860905e-31f; // 2⁻¹⁰⁰

// The least float c in [2⁻¹²⁶, 1] whose powWhole(c, n) ≥ kPowFloor: powPositive raises
// max(x, c), so every product is at least that.
constexpr float wholeFloor(unsigned n) {
    std::uint32_t lo = 0x00800000u, hi = 0x3F800000u; // the bits of 2⁻¹²⁶ and of 1
    while (lo < hi) {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        if (powWhole(std::bit_cast<float>(mid), n) >= kPowFloor)
            hi = mid;
        else
            lo = mid + 1;
    }
    return std::bit_cast<float>(lo);
}
inline constexpr auto kWholeFloor = [] {
    std::array<float, std::size_t(kMaxWholeExponent) + 1> floor{};
    for (unsigned n = 1; n < floor.size(); ++n) floor[n] = wholeFloor(n);
    return floor;
}();

// x^sh for x ≥ 0 and sh > 0, as GLSL's pow, 0 where x = 0 and at least kPowFloor elsewhere:
// for a whole sh up to kMaxWholeExponent by multiplication (a tenth of exp2's work for the
// default 3), otherwise exp2(sh·log2 x), relative error about 1e-7·(1 + sh·|log2 x|). Both are
// far below what an 8-bit channel can show; which one a pixel gets depends on sh alone.
template <class F> inline F powPositive(F x, float sh) {
    const F tiny = lanes<F>(1.17549435e-38f);
    F positive = greater(x, tiny);
    if (wholeExponent(sh)) {
        const unsigned n = unsigned(sh);
        return maskAnd(positive, powWhole(max(x, lanes<F>(kWholeFloor[n])), n));
    }
    F r = exp2(max(log2Positive(max(x, tiny)) * sh, lanes<F>(-100.0f))); // ≥ kPowFloor
    return maskAnd(positive, r);
}

} // namespace PHONG_SIMD_ISA

} // namespace phong::soft::simd
