// Sampler, AVX2 part: a whole trilinear lookup of one quad in 8 lanes — lanes 0–3 are the 4
// pixels at the first mip level, lanes 4–7 the same pixels at the second — with hardware
// gathers for the texels. This file alone is compiled with -mavx2 (CMakeLists.txt); the AVX2
// fragment shader (fragment_shader.hpp) calls it, so it runs only where avx2Available().
//
// Consumes: Texture levels and a QuadCoords, like sampleQuad.
// Produces: the same QuadColours as detail::sampleQuadScalar and sampleQuadSse2, bit for bit
// (sampler_test.cpp compares all three): the rules and their Mesa sources are in sampler.cpp,
// the 16-bit lerp identity in sampler_simd.cpp.
//
// The SSE2 path filters one level at a time and assembles each gathered texel vector through
// memory; here both levels share every instruction, and a gather replaces 16 scalar loads.
#include "soft/sampler.hpp"
#include "soft/sampler_lod.hpp"

#if !defined(__AVX2__)
#error "sampler_avx2.cpp must be compiled with -mavx2"
#endif

#include <immintrin.h>

namespace phong::soft::detail {

namespace {

struct Axis8 {
    __m256i i0, i1, weight; // 8 × int32
};

// linearAxis of sampler.cpp for 8 lanes, each with its own level's `size` along this axis.
Axis8 linearAxis(__m256 s, __m256i size, bool repeat, bool basePot) {
    const __m256i one = _mm256_set1_epi32(1);
    const __m256i last = _mm256_sub_epi32(size, one);
    const __m256i minus128 = _mm256_set1_epi32(-128);
    const __m256i mask255 = _mm256_set1_epi32(255);
    if (repeat && !basePot) {
        // floor by roundps: NaN, Inf and |x| ≥ 2^23 pass through, as floorFast leaves them.
        const __m256 f = _mm256_sub_ps(s, _mm256_floor_ps(s));
        const __m256 scaled = _mm256_mul_ps(_mm256_mul_ps(f, _mm256_cvtepi32_ps(size)), _mm256_set1_ps(256.0f));
        const __m256i c = _mm256_add_epi32(_mm256_cvtps_epi32(scaled), minus128);
        __m256i i0 = _mm256_srai_epi32(c, 8);
        i0 = _mm256_blendv_epi8(i0, last, _mm256_cmpgt_epi32(_mm256_setzero_si256(), i0)); // negative → last
        i0 = _mm256_min_epi32(i0, last);
        const __m256i i1 = _mm256_andnot_si256(_mm256_cmpeq_epi32(i0, last), _mm256_add_epi32(i0, one));
        return {i0, i1, _mm256_and_si256(c, mask255)};
    }
    const __m256 scale = _mm256_cvtepi32_ps(_mm256_slli_epi32(size, 8)); // float(size << 8)
    const __m256i c = _mm256_add_epi32(_mm256_cvtps_epi32(_mm256_mul_ps(s, scale)), minus128);
    const __m256i i = _mm256_srai_epi32(c, 8);
    const __m256i i1 = _mm256_add_epi32(i, one);
    if (repeat) return {_mm256_and_si256(i, last), _mm256_and_si256(i1, last), _mm256_and_si256(c, mask255)};
    const __m256i zero = _mm256_setzero_si256();
    return {_mm256_min_epi32(_mm256_max_epi32(i, zero), last), _mm256_min_epi32(_mm256_max_epi32(i1, zero), last),
            _mm256_and_si256(c, mask255)};
}

// The RGBA8 texels at texel offsets `at`: lanes 0–3 from level0's pixels, 4–7 from level1's.
__m256i gather(const std::uint8_t* level0, const std::uint8_t* level1, __m256i at) {
    const __m128i lo = _mm_i32gather_epi32(reinterpret_cast<const int*>(level0), _mm256_castsi256_si128(at), 4);
    const __m128i hi = _mm_i32gather_epi32(reinterpret_cast<const int*>(level1), _mm256_extracti128_si256(at, 1), 4);
    return _mm256_set_m128i(hi, lo);
}

// a + (((b − a)·w + 128) >> 8) on 16 × u16 lanes holding 8-bit values (sampler_simd.cpp's
// lerp16, twice as wide).
__m256i lerp16(__m256i a, __m256i b, __m256i w) {
    __m256i sum = _mm256_slli_epi16(a, 8);
    sum = _mm256_add_epi16(sum, _mm256_mullo_epi16(w, b));
    sum = _mm256_sub_epi16(sum, _mm256_mullo_epi16(w, a));
    sum = _mm256_add_epi16(sum, _mm256_set1_epi16(128));
    return _mm256_srli_epi16(sum, 8);
}

// Per-lane int32 weights → 16-bit lanes, each repeated for the 4 channels, laid out as
// _mm256_unpack{lo,hi}_epi8 lay out the texels (within each 128-bit half): lo = pixels 0,1
// of each half, hi = pixels 2,3.
void broadcastWeights(__m256i w, __m256i& lo, __m256i& hi) {
    const __m256i w16 = _mm256_packs_epi32(w, w);
    const __m256i pairs = _mm256_unpacklo_epi16(w16, w16);
    lo = _mm256_unpacklo_epi32(pairs, pairs);
    hi = _mm256_unpackhi_epi32(pairs, pairs);
}

// 8-bit RGBA of pixels 0–3 (16-bit lanes: lo = pixels 0,1; hi = 2,3) → SoA floats v·(1/255).
QuadColours toFloats(__m128i lo, __m128i hi) {
    const __m256 scale = _mm256_set1_ps(static_cast<float>(1.0 / 255.0));
    // pixel p's RGBA as floats: p01 = pixels 0 | 1, p23 = pixels 2 | 3.
    const __m256 p01 = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(lo)), scale);
    const __m256 p23 = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(hi)), scale);
    // Transpose 4 pixels × 4 channels: unpacks within the halves, then across them.
    const __m256 a = _mm256_unpacklo_ps(p01, p23); // r0 r2 g0 g2 | r1 r3 g1 g3
    const __m256 b = _mm256_unpackhi_ps(p01, p23); // b0 b2 a0 a2 | b1 b3 a1 a3
    const __m128 aLo = _mm256_castps256_ps128(a), aHi = _mm256_extractf128_ps(a, 1);
    const __m128 bLo = _mm256_castps256_ps128(b), bHi = _mm256_extractf128_ps(b, 1);
    QuadColours out;
    _mm_storeu_ps(out.r, _mm_unpacklo_ps(aLo, aHi)); // r0 r1 r2 r3
    _mm_storeu_ps(out.g, _mm_unpackhi_ps(aLo, aHi));
    _mm_storeu_ps(out.b, _mm_unpacklo_ps(bLo, bHi));
    _mm_storeu_ps(out.a, _mm_unpackhi_ps(bLo, bHi));
    return out;
}

} // namespace

QuadColours sampleQuadAvx2(const Texture& texture, const QuadCoords& q) {
    if (texture.filter == Filter::Nearest || texture.levels.empty() || texture.levels[0].empty())
        return sampleQuad(texture, q);
    MipBlend mip;
    if (texture.filter == Filter::Trilinear) mip = lod::mipBlend(lod::quadLod(texture, q), int(texture.levels.size()));
    const Image& img0 = texture.levels[std::size_t(mip.level0)];
    const Image& img1 = texture.levels[std::size_t(mip.level1)];
    const bool repeat = texture.wrap == Wrap::Repeat;

    const __m128 s4 = _mm_loadu_ps(q.s), t4 = _mm_loadu_ps(q.t);
    const __m256 s = _mm256_set_m128(s4, s4), t = _mm256_set_m128(t4, t4);
    const __m256i width = _mm256_set_m128i(_mm_set1_epi32(img1.width), _mm_set1_epi32(img0.width));
    const __m256i height = _mm256_set_m128i(_mm_set1_epi32(img1.height), _mm_set1_epi32(img0.height));
    const Axis8 x = linearAxis(s, width, repeat, lod::isPowerOfTwo(texture.width()));
    const Axis8 y = linearAxis(t, height, repeat, lod::isPowerOfTwo(texture.height()));

    // Texel offsets y·width + x (below 2^28 for any texture phong accepts).
    const __m256i row0 = _mm256_mullo_epi32(y.i0, width), row1 = _mm256_mullo_epi32(y.i1, width);
    const std::uint8_t* base0 = img0.pixels.data();
    const std::uint8_t* base1 = mip.weight > 0 ? img1.pixels.data() : base0; // lanes 4–7 unused then
    const __m256i v00 = gather(base0, base1, _mm256_add_epi32(row0, x.i0));
    const __m256i v01 = gather(base0, base1, _mm256_add_epi32(row0, x.i1));
    const __m256i v10 = gather(base0, base1, _mm256_add_epi32(row1, x.i0));
    const __m256i v11 = gather(base0, base1, _mm256_add_epi32(row1, x.i1));

    __m256i wxLo, wxHi, wyLo, wyHi;
    broadcastWeights(x.weight, wxLo, wxHi);
    broadcastWeights(y.weight, wyLo, wyHi);
    const __m256i zero = _mm256_setzero_si256();
    // Across (s) on both rows, then down (t): lp_build_lerp_2d.
    const __m256i topLo = lerp16(_mm256_unpacklo_epi8(v00, zero), _mm256_unpacklo_epi8(v01, zero), wxLo);
    const __m256i topHi = lerp16(_mm256_unpackhi_epi8(v00, zero), _mm256_unpackhi_epi8(v01, zero), wxHi);
    const __m256i botLo = lerp16(_mm256_unpacklo_epi8(v10, zero), _mm256_unpacklo_epi8(v11, zero), wxLo);
    const __m256i botHi = lerp16(_mm256_unpackhi_epi8(v10, zero), _mm256_unpackhi_epi8(v11, zero), wxHi);
    const __m256i lo = lerp16(topLo, botLo, wyLo); // level0 pixels 0,1 | level1 pixels 0,1
    const __m256i hi = lerp16(topHi, botHi, wyHi); // level0 pixels 2,3 | level1 pixels 2,3
    __m128i outLo = _mm256_castsi256_si128(lo), outHi = _mm256_castsi256_si128(hi);
    if (mip.weight > 0) { // lp_build_sample_mipmap: the level blend, one more 8-bit lerp
        const __m256i a = _mm256_set_m128i(outHi, outLo);
        const __m256i b = _mm256_set_m128i(_mm256_extracti128_si256(hi, 1), _mm256_extracti128_si256(lo, 1));
        const __m256i blended = lerp16(a, b, _mm256_set1_epi16(static_cast<short>(mip.weight)));
        outLo = _mm256_castsi256_si128(blended);
        outHi = _mm256_extracti128_si256(blended, 1);
    }
    return toFloats(outLo, outHi);
}

} // namespace phong::soft::detail
