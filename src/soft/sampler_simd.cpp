// Sampler, SSE2 part: bilinear and trilinear filtering of a whole quad (4 pixels) at once.
//
// Consumes: Texture levels and a QuadCoords, like sampleQuad.
// Produces: the same QuadColours as detail::sampleQuadScalar, bit for bit (sampler_test.cpp
// compares them on random inputs); the rules and their Mesa sources are in sampler.cpp.
//
// SSE2 is the x86-64 baseline, so no runtime dispatch is needed. The 16-bit lerp uses
//     ((a << 8) + w·b − w·a + 128) >> 8   (mod 2^16, logical shift)
// which equals a + (((b − a)·w + 128) >> 8): the exact sum lies in [0, 65535], so computing
// it modulo 2^16 with pmullw loses nothing — and avoids SSSE3's pmulhrsw that llvmpipe uses.

#include "soft/sampler.hpp"
#include "soft/sampler_lod.hpp"

#if defined(__SSE2__)

#include <cstring>
#include <emmintrin.h>

namespace phong::soft::detail {

namespace {

struct AxisV {
    __m128i i0, i1, weight; // 4 × int32
};

// Per level and axis: what the coordinate mapping needs, computed once per call.
struct AxisParams {
    int size;
    bool repeat;
    bool basePot; // level 0's size is a power of two (llvmpipe's static pot_width/pot_height)
};

inline __m128i select(__m128i mask, __m128i a, __m128i b) {
    return _mm_or_si128(_mm_and_si128(mask, a), _mm_andnot_si128(mask, b));
}

inline __m128i minEpi32(__m128i a, __m128i b) { return select(_mm_cmpgt_epi32(a, b), b, a); }
inline __m128i maxEpi32(__m128i a, __m128i b) { return select(_mm_cmpgt_epi32(a, b), a, b); }

// floor without SSE4.1: values ≥ 2^23 in magnitude, Inf and NaN are already integral (or NaN)
// and pass through, as roundps would leave them.
inline __m128 floorPs(__m128 x) {
    const __m128 absX = _mm_andnot_ps(_mm_set1_ps(-0.0f), x);
    const __m128 passThrough = _mm_cmpnlt_ps(absX, _mm_set1_ps(8388608.0f)); // true for NaN too
    __m128 t = _mm_cvtepi32_ps(_mm_cvttps_epi32(x));
    t = _mm_sub_ps(t, _mm_and_ps(_mm_cmpgt_ps(t, x), _mm_set1_ps(1.0f)));
    return _mm_or_ps(_mm_and_ps(passThrough, x), _mm_andnot_ps(passThrough, t));
}

// Texel indices and 8-bit weights along one axis (see linearAxis in sampler.cpp).
AxisV linearAxis(__m128 s, const AxisParams& a) {
    const __m128i last = _mm_set1_epi32(a.size - 1);
    const __m128i minus128 = _mm_set1_epi32(-128);
    const __m128i mask255 = _mm_set1_epi32(255);
    if (a.repeat && !a.basePot) {
        const __m128 f = _mm_sub_ps(s, floorPs(s));
        const __m128 scaled = _mm_mul_ps(_mm_mul_ps(f, _mm_set1_ps(float(a.size))), _mm_set1_ps(256.0f));
        const __m128i c = _mm_add_epi32(_mm_cvtps_epi32(scaled), minus128);
        __m128i i0 = _mm_srai_epi32(c, 8);
        i0 = select(_mm_cmplt_epi32(i0, _mm_setzero_si128()), last, i0);
        i0 = minEpi32(i0, last);
        const __m128i atLast = _mm_cmpeq_epi32(i0, last);
        const __m128i i1 = _mm_andnot_si128(atLast, _mm_add_epi32(i0, _mm_set1_epi32(1)));
        return {i0, i1, _mm_and_si128(c, mask255)};
    }
    const __m128i c = _mm_add_epi32(_mm_cvtps_epi32(_mm_mul_ps(s, _mm_set1_ps(float(a.size << 8)))), minus128);
    const __m128i i = _mm_srai_epi32(c, 8);
    const __m128i i1 = _mm_add_epi32(i, _mm_set1_epi32(1));
    if (a.repeat) return {_mm_and_si128(i, last), _mm_and_si128(i1, last), _mm_and_si128(c, mask255)};
    const __m128i zero = _mm_setzero_si128();
    return {minEpi32(maxEpi32(i, zero), last), minEpi32(maxEpi32(i1, zero), last), _mm_and_si128(c, mask255)};
}

// Per-pixel int32 weights (0..255) → 16-bit lanes, each repeated for the 4 channels:
// lo = pixels 0,1 (8 lanes), hi = pixels 2,3.
inline void broadcastWeights(__m128i w, __m128i& lo, __m128i& hi) {
    const __m128i w16 = _mm_packs_epi32(w, w);          // w0 w1 w2 w3 w0 w1 w2 w3
    const __m128i pairs = _mm_unpacklo_epi16(w16, w16); // w0 w0 w1 w1 w2 w2 w3 w3
    lo = _mm_unpacklo_epi32(pairs, pairs);              // w0 ×4, w1 ×4
    hi = _mm_unpackhi_epi32(pairs, pairs);              // w2 ×4, w3 ×4
}

// a + (((b − a)·w + 128) >> 8) on 8 × u16 lanes holding 8-bit values.
inline __m128i lerp16(__m128i a, __m128i b, __m128i w) {
    __m128i sum = _mm_slli_epi16(a, 8);
    sum = _mm_add_epi16(sum, _mm_mullo_epi16(w, b));
    sum = _mm_sub_epi16(sum, _mm_mullo_epi16(w, a));
    sum = _mm_add_epi16(sum, _mm_set1_epi16(128));
    return _mm_srli_epi16(sum, 8);
}

inline std::uint32_t load32(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

// The quad's 4 pixels filtered at one level, as 16-bit lanes: lo = pixels 0,1; hi = 2,3.
void bilinear(const Texture& tex, int level, const __m128& s, const __m128& t, __m128i& lo, __m128i& hi) {
    const Image& img = tex.levels[std::size_t(level)];
    const bool repeat = tex.wrap == Wrap::Repeat;
    const int w0 = tex.width(), h0 = tex.height();
    const AxisV x = linearAxis(s, {img.width, repeat, lod::isPowerOfTwo(w0)});
    const AxisV y = linearAxis(t, {img.height, repeat, lod::isPowerOfTwo(h0)});

    alignas(16) std::int32_t x0[4], x1[4], y0[4], y1[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(x0), x.i0);
    _mm_store_si128(reinterpret_cast<__m128i*>(x1), x.i1);
    _mm_store_si128(reinterpret_cast<__m128i*>(y0), y.i0);
    _mm_store_si128(reinterpret_cast<__m128i*>(y1), y.i1);

    // Gather: texels [row][column] of the 4 pixels, one 32-bit RGBA8 per pixel and lane.
    const std::uint8_t* base = img.pixels.data();
    const std::size_t stride = std::size_t(img.width) * 4;
    alignas(16) std::uint32_t t00[4], t01[4], t10[4], t11[4];
    for (int p = 0; p < 4; ++p) {
        const std::uint8_t* row0 = base + std::size_t(y0[p]) * stride;
        const std::uint8_t* row1 = base + std::size_t(y1[p]) * stride;
        t00[p] = load32(row0 + std::size_t(x0[p]) * 4);
        t01[p] = load32(row0 + std::size_t(x1[p]) * 4);
        t10[p] = load32(row1 + std::size_t(x0[p]) * 4);
        t11[p] = load32(row1 + std::size_t(x1[p]) * 4);
    }
    const __m128i zero = _mm_setzero_si128();
    const __m128i v00 = _mm_load_si128(reinterpret_cast<const __m128i*>(t00));
    const __m128i v01 = _mm_load_si128(reinterpret_cast<const __m128i*>(t01));
    const __m128i v10 = _mm_load_si128(reinterpret_cast<const __m128i*>(t10));
    const __m128i v11 = _mm_load_si128(reinterpret_cast<const __m128i*>(t11));

    __m128i wxLo, wxHi, wyLo, wyHi;
    broadcastWeights(x.weight, wxLo, wxHi);
    broadcastWeights(y.weight, wyLo, wyHi);
    // Across (s) on both rows, then down (t): lp_build_lerp_2d.
    const __m128i topLo = lerp16(_mm_unpacklo_epi8(v00, zero), _mm_unpacklo_epi8(v01, zero), wxLo);
    const __m128i topHi = lerp16(_mm_unpackhi_epi8(v00, zero), _mm_unpackhi_epi8(v01, zero), wxHi);
    const __m128i botLo = lerp16(_mm_unpacklo_epi8(v10, zero), _mm_unpacklo_epi8(v11, zero), wxLo);
    const __m128i botHi = lerp16(_mm_unpackhi_epi8(v10, zero), _mm_unpackhi_epi8(v11, zero), wxHi);
    lo = lerp16(topLo, botLo, wyLo);
    hi = lerp16(topHi, botHi, wyHi);
}

// 16-bit lanes (RGBA of pixels 0,1 | 2,3) → SoA floats v · float(1/255).
QuadColours toFloats(__m128i lo, __m128i hi) {
    const __m128i zero = _mm_setzero_si128();
    const __m128 scale = _mm_set1_ps(static_cast<float>(1.0 / 255.0));
    __m128 p0 = _mm_mul_ps(_mm_cvtepi32_ps(_mm_unpacklo_epi16(lo, zero)), scale);
    __m128 p1 = _mm_mul_ps(_mm_cvtepi32_ps(_mm_unpackhi_epi16(lo, zero)), scale);
    __m128 p2 = _mm_mul_ps(_mm_cvtepi32_ps(_mm_unpacklo_epi16(hi, zero)), scale);
    __m128 p3 = _mm_mul_ps(_mm_cvtepi32_ps(_mm_unpackhi_epi16(hi, zero)), scale);
    _MM_TRANSPOSE4_PS(p0, p1, p2, p3); // now p0 = r of the 4 pixels, p1 = g, ...
    QuadColours out;
    _mm_storeu_ps(out.r, p0);
    _mm_storeu_ps(out.g, p1);
    _mm_storeu_ps(out.b, p2);
    _mm_storeu_ps(out.a, p3);
    return out;
}

} // namespace

QuadColours sampleQuadSse2(const Texture& texture, const QuadCoords& q) {
    MipBlend mip;
    if (texture.filter == Filter::Trilinear) mip = lod::mipBlend(lod::quadLod(texture, q), int(texture.levels.size()));
    const __m128 s = _mm_loadu_ps(q.s);
    const __m128 t = _mm_loadu_ps(q.t);
    __m128i lo, hi;
    bilinear(texture, mip.level0, s, t, lo, hi);
    if (mip.weight > 0) { // lp_build_sample_mipmap: the second level only when its weight is > 0
        __m128i lo1, hi1;
        bilinear(texture, mip.level1, s, t, lo1, hi1);
        const __m128i w = _mm_set1_epi16(static_cast<short>(mip.weight));
        lo = lerp16(lo, lo1, w);
        hi = lerp16(hi, hi1, w);
    }
    return toFloats(lo, hi);
}

} // namespace phong::soft::detail

#endif // __SSE2__
