// Sampler: texture lookups for one 2×2 fragment quad, as Mesa's llvmpipe performs them —
// one LOD per quad from the quad's coordinate differences, RGBA8 filtering with 8-bit
// weights and integer lerps (so that soft and gl agree exactly, DESIGN.md §2).
//
// Consumes: a Texture (its mip chain) and the texture coordinates of the quad's 4 pixels.
// Produces: 4 RGBA colours in [0, 1] (unorm8 values / 255).
//
// The exact rules (and where in Mesa 22.3 they come from) are written at the top of
// sampler.cpp; sampler_simd.cpp is the SSE2 form of the same arithmetic, sampler_avx2.cpp the
// AVX2 form.
#pragma once

#include <phong/texture.hpp>

#include <cstdint>
#include <immintrin.h>

namespace phong::soft {

// Pixel order inside a quad: 0 = (x, y), 1 = (x+1, y), 2 = (x, y+1), 3 = (x+1, y+1), in GL
// window coordinates (y up), x and y even. ds/dx = s[1] − s[0], ds/dy = s[2] − s[0].
struct QuadCoords {
    float s[4];
    float t[4];
};

struct QuadColours {
    float r[4], g[4], b[4], a[4];
};

// Samples with the texture's own filter and wrap (Texture::filter, Texture::wrap).
// Never allocates; NaN/Inf coordinates give a deterministic in-range texel, never a crash.
QuadColours sampleQuad(const Texture& texture, const QuadCoords& coords);

// The quad's level of detail as llvmpipe computes it (0.5·fast_log2(rho²), rho measured in
// level-0 texels per pixel). lod ≤ 0 means magnification. Exposed for tests.
float quadLod(const Texture& texture, const QuadCoords& coords);

// Which two levels a LOD blends and the 8-bit weight of the second (0 = level0 only).
struct MipBlend {
    int level0 = 0;
    int level1 = 0;
    int weight = 0; // 0..255
};
MipBlend mipBlend(float lod, int levelCount);

namespace detail {
// The same sampling written one pixel at a time with plain C++: the portable path (used where
// SSE2 is missing, and for Filter::Nearest) and the reference the SIMD path is tested against.
QuadColours sampleQuadScalar(const Texture& texture, const QuadCoords& coords);
#if defined(__SSE2__)
// Filter::Trilinear and Filter::Bilinear, 4 pixels at once with SSE2 (baseline x86-64).
QuadColours sampleQuadSse2(const Texture& texture, const QuadCoords& coords);
#endif
// Every filter, both mip levels of a quad in one 8-lane pass with AVX2 gathers
// (sampler_avx2.cpp). Call only where avx2Available() (fragment_stage.hpp).
QuadColours sampleQuadAvx2(const Texture& texture, const QuadCoords& coords);
// Four quads at once (quad q in s[4q..4q+3], t[4q..4q+3]) with AVX-512 (sampler_avx512.cpp):
// the red, green and blue of 4 sampleQuadAvx2 calls, bit for bit. Call only where
// avx512Available() (fragment_stage.hpp).
struct QuadsRgb {
    float r[16], g[16], b[16];
};
void sampleQuadsAvx512(const Texture& texture, const float* s, const float* t, QuadsRgb& out);
// The same texels as RGBA8, alpha 255: what the framebuffer makes of sampleQuadsAvx512's colours
// unchanged (md = texel × 1, Shading::None), since its conversion returns each 8-bit channel.
void sampleQuadsRgba8Avx512(const Texture& texture, const float* s, const float* t, std::uint32_t out[16]);
// sampleQuadsRgba8Avx512 of `count` (≤ kMaxSpanBatches) batches of 16 pixels side by side:
// s[16k..16k+15], t[…] → out[16k..16k+15].
inline constexpr int kMaxSpanBatches = 4;
void sampleSpansRgba8Avx512(const Texture& texture, const float* s, const float* t, int count, std::uint32_t* out);
// The same texels straight into an image, where they are the pixels (Shading::None, a white
// colour map): batch k's 16 pixels, 4 quads side by side, as the 8 pixels from row0 + 32k bytes
// and the 8 from row1 + 32k (the pixel rows of the quads' first and second lines).
void sampleSpansToRowsAvx512(const Texture& texture, const float* s, const float* t, int count, std::uint8_t* row0,
                             std::uint8_t* row1);
// Packed lanes (fragment_stage_avx512.cpp: the covered pixels of several quads in one vector):
// each lane brings the mip level and weight its quad's LOD gave. quadMipAvx512 computes them for
// 4 quads in quad layout (as sampleQuadsAvx512 does; the fragment stage's packed lanes inline
// the same, sampler_mip_avx512.hpp); sampleLane*Avx512 then filter 16 lanes
// each at its own level, texels identical to its quad's sampleQuadsAvx512. Only for textures
// where packedLanesServe (not Nearest, a level 0, at most 16 levels).
bool packedLanesServe(const Texture& texture);
void quadMipAvx512(const Texture& texture, const float* s, const float* t, std::int32_t level0[16],
                   std::int32_t weight[16]);
void sampleLanesAvx512(const Texture& texture, const float* s, const float* t, const std::int32_t* level0,
                       const std::int32_t* weight, QuadsRgb& out);
// The same texels as RGBA8, alpha 255, of `rows` rows of 16 lanes side by side (the sampler's
// work for each row overlapping the next's): s[16k..16k+15], t[…], level0[…], weight[…] →
// out[16k..16k+15].
void sampleLaneRowsRgba8Avx512(const Texture& texture, const float* s, const float* t, const std::int32_t* level0,
                               const std::int32_t* weight, int rows, std::uint32_t* out);
// a + ((b − a)·w + 128) >> 8, llvmpipe's 8-bit lerp (pmulhrsw form), w in 0..255.
inline int lerp8(int a, int b, int w) { return a + (((b - a) * w + 128) >> 8); }
} // namespace detail

} // namespace phong::soft
