// Rasterizer for 4× multisampling (issue 17), pass 1 of a tile like rasterizer.hpp, once per
// sample: llvmpipe's multisample rasterizer (lp_rast_tri.c with MULTISAMPLE) evaluates every
// edge at each of its 4 sample positions (lp_sample_pos_4x, the standard D3D/Vulkan pattern
// (0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875), snapped to 1/256 px as its
// fixed_sample_pos) and depth-tests z interpolated there. Moving a triangle's edge constants
// and z plane by a sample's offset from the pixel centre gives that sample's coverage with the
// single-sample rasterizer, bit for bit the same integer edge values llvmpipe forms.
//
// Consumes: the tile's triangles in draw order (set up by setupTriangleMsaa).
// Produces: per sample a depth and triangle-id buffer (MsaaTileBuffers).
#pragma once

#include "soft/rasterizer.hpp"

namespace phong::soft {

constexpr int kMsaaSamples = 4;

// Sample s's offset from the pixel centre in 1/256 px, GL window coordinates (y up, which is
// llvmpipe's row order for a framebuffer object): lp_sample_pos_4x · 256 − 128.
struct SampleOffset {
    int x, y;
};
inline constexpr SampleOffset kSampleOffsets[kMsaaSamples] = {{-32, -96}, {96, -32}, {-96, 32}, {32, 96}};

struct MsaaTileBuffers {
    TileBuffers sample[kMsaaSamples];
};

// The triangle as seen at sample s: E(x, y) of every edge and z(x, y) at that sample of pixel
// (x, y) instead of its centre. Bounds, ids and flags are unchanged.
SetupTriangle atSample(const SetupTriangle& t, int s);

// Depth-tests the triangle at every sample of the tile's pixels, writing `id` where it wins.
void rasterizeTriangleMsaa(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY, MsaaTileBuffers& b,
                           bool avx2, bool avx512 = false);

// Whether the one-pass rasterizers below take the triangle: it spans under 31 px each way
// (its edges' steps are its vertices' differences), so that its bounds, samples' reach
// included, are at most 32 px, kMaxGroups groups of 8 from an 8-aligned column, and every
// edge value over them fits the 32 bits they step in (the TRI_16 argument, with room to
// spare: |E| < 2^28 there, 2^20 once reduced).
constexpr int kMaxGroups = 5;
bool onePassFits(const SetupTriangle& t);

// A small triangle's reduced edge values (rasterizer.hpp) at pixel (x0, y0) for sample 0
// (`base`), each sample's constant offset from them and their largest, and each sample's z
// constant (atSample's): what the one-pass rasterizers below step from.
struct SampleEdges {
    std::int32_t base[3];
    std::int32_t delta[3][kMsaaSamples];
    std::int32_t maxDelta[3];
    float a0[kMsaaSamples];
};
SampleEdges sampleEdges(const SetupTriangle& t, int x0, int y0);

// The same for a triangle onePassFits takes, all 4 samples in one pass with AVX2
// (rasterizer_msaa_avx2.cpp): call only where avx2Available(). Bit-identical to the above.
void rasterizeSmallTriangleMsaaAvx2(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY, MsaaTileBuffers& b);
// The same with AVX-512, two rows per vector (rasterizer_msaa_avx512.cpp): call only where
// avx512Available().
void rasterizeSmallTriangleMsaaAvx512(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY,
                                      MsaaTileBuffers& b);

} // namespace phong::soft
