// Rasterizer for 4× multisampling (issue 17), pass 1 of a tile like rasterizer.hpp, at every
// sample at once: llvmpipe's multisample rasterizer (lp_rast_tri.c with MULTISAMPLE) evaluates
// every edge at each of its 4 sample positions (lp_sample_pos_4x, the standard D3D/Vulkan
// pattern (0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875), snapped to 1/256 px as
// its fixed_sample_pos) and depth-tests z interpolated there. Moving a triangle's edge constants
// and z plane by a sample's offset from the pixel centre (atSample) gives that sample's coverage
// with the single-sample rasterizer, bit for bit the integer edge values llvmpipe forms; this
// one forms the same values for a quad's 16 samples in one vector.
//
// Consumes: the tile's triangles in draw order (set up by setupTriangleMsaa).
// Produces: the tile's depth and triangle id at every sample (MsaaTileBuffers), and which row
//           pairs any sample of is covered.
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

// A 4× tile's depth and triangle ids, a 2×2 quad's 16 samples side by side in one 64-byte line:
// quad (qx, qy) — tile-local pixels (2qx + (i & 1), 2qy + (i >> 1)), i = 0..3 — at
// 16 · (qy · kQuadsPerRow + qx), and within it sample s of pixel i at 4s + i. So a quad is one
// AVX-512 vector wherever it is read or written: the rasterizer's depth test (one aligned load
// and two masked stores for 16 samples), mergeSamples' agreement, the pairs and the resolve.
struct MsaaTileBuffers {
    static constexpr int kQuadsPerRow = kTileSize / 2;
    static constexpr int kSamples = kTileSize * kTileSize * kMsaaSamples;
    alignas(64) std::uint32_t depth[kSamples]; // z_w as 24-bit unorm
    alignas(64) std::uint32_t id[kSamples];    // 1 + the triangle's index in the tile's list, 0: none
    std::uint8_t rowCovered[kTileSize / 2];    // a sample of row pair [2i, 2i + 2) is covered

    // Where quad (lx, ly)'s samples begin (lx, ly: a pixel of it, tile-local).
    static constexpr std::size_t quadAt(int lx, int ly) {
        return 16 * (std::size_t(ly >> 1) * kQuadsPerRow + std::size_t(lx >> 1));
    }
    // Where sample s of tile-local pixel (lx, ly) lies.
    static constexpr std::size_t at(int lx, int ly, int s) {
        return quadAt(lx, ly) + std::size_t(4 * s + 2 * (ly & 1) + (lx & 1));
    }
};

// depth = 2^24 − 1 (the clear value 1.0), id = 0, no row covered.
void clearTile(MsaaTileBuffers& buffers);
// The same for buffers that clearTile cleared and the rasterizer then wrote.
void clearCoveredRows(MsaaTileBuffers& buffers);

// The triangle as seen at sample s: E(x, y) of every edge and z(x, y) at that sample of pixel
// (x, y) instead of its centre. Bounds, ids and flags are unchanged. (The single-sample
// rasterizer run with it at each sample is what the tests compare the 4× rasterizer with.)
SetupTriangle atSample(const SetupTriangle& t, int s);

// Depth-tests the triangle at every sample of the tile's pixels, writing `id` where it wins:
// triangles under 31 px each way (onePassFits) over their bounds at once, larger ones by 16×16
// blocks that a 64-bit test rejects, accepts whole or finds crossed by some edges. With
// AVX-512 (rasterizer_msaa_avx512.cpp) a quad's 16 samples per vector, otherwise (SSE2) a
// sample's 4 pixels per vector: bit for bit the same.
void rasterizeTriangleMsaa(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY, MsaaTileBuffers& b,
                           bool avx512);

// Whether a triangle spans under 31 px each way (its edges' steps are its vertices'
// differences), so that its bounds, samples' reach included, are at most 32 px and every edge
// value over them fits the 32 bits they step in (the TRI_16 argument, with room to spare:
// |E| < 2^28 there, 2^20 once reduced).
bool onePassFits(const SetupTriangle& t);

// A triangle's reduced edge values (rasterizer.hpp) at pixel (x0, y0) for sample 0 (`base`),
// each sample's constant offset from them, and each sample's z constant (atSample's): what the
// rasterizers step from over a region where the values fit 32 bits.
struct SampleEdges {
    std::int32_t base[3];
    std::int32_t delta[3][kMsaaSamples];
    float a0[kMsaaSamples];
};
SampleEdges sampleEdges(const SetupTriangle& t, int x0, int y0);

// What the rasterizer's inner loop depth-tests: tile-local quads qx0..qx1 × qy0..qy1, the
// edges' values stepped from `edges` (at the pixel of quad (qx0, qy0)'s first; an edge that
// accepts the whole region has base 2^30 and no steps, so it never rejects a sample), the
// lanes of pixels outside the triangle's bounds masked off.
struct MsaaRegion {
    int qx0, qx1, qy0, qy1;
    SampleEdges edges;
    std::int32_t sx[3], sy[3]; // reduced steps per pixel in x and y
    bool testEdges;            // false: the region is inside every edge
};
namespace detail {
// The region's depth test with AVX-512, a quad per vector (rasterizer_msaa_avx512.cpp): call
// only where avx512Available().
void rasterizeRegionMsaaAvx512(const SetupTriangle& t, const MsaaRegion& r, std::uint32_t id, int tileX, int tileY,
                               MsaaTileBuffers& b);
// A triangle onePassFits takes, over its bounds in the tile: the region regionOf would give,
// its lanes computed in 32 bits without sampleEdges' 64-bit products.
void rasterizeSmallTriangleMsaaAvx512(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY,
                                      MsaaTileBuffers& b);
} // namespace detail

} // namespace phong::soft
