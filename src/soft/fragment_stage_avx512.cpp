// Fragment stage, AVX-512 part: the fragment shader (fragment_shader.hpp) four quads at a
// time, in 16-wide vectors, and the span store for 8×2 pixels one triangle covers. This file
// alone is compiled with the AVX-512 flags, -mfma and -ffp-contract=fast (CMakeLists.txt), as
// the AVX2 build is: the same expressions fuse the same way, so every lane equals the AVX2
// build's bit for bit (SoftRenderer.Avx512AndAvx2ImagesAreByteIdentical). fragment_stage.cpp
// calls it only where avx512Available().
//
// Consumes: four quads of one object with their Interpolants, or 8×2 pixels of one triangle.
// Produces: their QuadColours; for a span, its RGBA8 pixels in the framebuffer (framebuffer.cpp's
//           conversion: clamp, × 255, round to nearest even, alpha 255).
#include "soft/fragment_shader.hpp"

#if !defined(PHONG_SIMD_AVX512)
#error "fragment_stage_avx512.cpp must be compiled with -mavx512f -mavx512dq -mavx512bw -mavx512vl -mfma"
#endif

namespace phong::soft {

void shadeQuadsAvx512(const FrameShading& frame, const FragmentStage::Interpolants* const in[4], const int x[4],
                      const int y[4], QuadColour out[4]) {
    const bool oneTriangle = in[1] == in[0] && in[2] == in[0] && in[3] == in[0]; // then planes are broadcast
    fragment::QuadBatch<simd::F16> batch{
        {in[0], in[1], in[2], in[3]}, {x[0], x[1], x[2], x[3]}, {y[0], y[1], y[2], y[3]}, oneTriangle};
    fragment::shadeQuads(frame, batch, out);
}

namespace {

__m512i unorm8(simd::F16 c) { return _mm512_cvtps_epi32(simd::clamp(c, 0.0f, 1.0f) * simd::lanes<simd::F16>(255.0f)); }

} // namespace

void shadeSpanAvx512(const FrameShading& frame, const FragmentStage::Interpolants& in, int x, int y,
                     const Framebuffer& fb) {
    const fragment::QuadBatch<simd::F16> batch{{&in, &in, &in, &in}, {x, x + 2, x + 4, x + 6}, {y, y, y, y}, true};
    const simd::Vec3<simd::F16> c = fragment::shadeColour(frame, batch);
    __m512i rgba = _mm512_or_si512(unorm8(c.x), _mm512_slli_epi32(unorm8(c.y), 8));
    rgba = _mm512_or_si512(rgba, _mm512_slli_epi32(unorm8(c.z), 16));
    rgba = _mm512_or_si512(rgba, _mm512_set1_epi32(std::int32_t(0xFF000000u)));
    // Lanes are quad pixels (x, y), (x+1, y), (x, y+1), (x+1, y+1) of 4 quads: rows apart.
    rgba = _mm512_permutexvar_epi32(_mm512_setr_epi32(0, 1, 4, 5, 8, 9, 12, 13, 2, 3, 6, 7, 10, 11, 14, 15), rgba);
    Image& img = *fb.image;
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(img.at(x, img.height - 1 - y)), _mm512_castsi512_si256(rgba));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(img.at(x, img.height - 2 - y)), _mm512_extracti64x4_epi64(rgba, 1));
}

} // namespace phong::soft
