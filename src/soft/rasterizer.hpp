// Rasterizer, pass 1 of a tile ("hidden surface first"): llvmpipe's rasterizer *consumes*
// the bins setup built (lp_rast_tri.c, lp_rast_tri_tmp.h): per triangle a block descent
// 64 → 16 → 4 that trivially rejects or accepts blocks by the edge functions, and a SIMD
// 4×4 coverage mask where an edge crosses. Instead of shading, each covered pixel takes
// part in the depth test (LESS, against a 24-bit unorm depth as llvmpipe compares a
// DEPTH_COMPONENT24 buffer) and the winner's id is kept. Pass 2 (fragment_stage) then
// shades every pixel once, with the triangle that won. With AVX-512, 16×16 blocks a triangle
// covers whole are depth-tested 16 pixels per vector.
//
// Consumes: the tile's triangles in draw order (SetupTriangle: edges, z plane, bounds).
// Produces: the tile's depth buffer and triangle-id buffer (0 = nothing drawn), and which
//           row pairs any triangle covers.
#pragma once

#include "soft/pipeline.hpp"

namespace phong::soft {

struct TileBuffers {
    alignas(64) std::uint32_t depth[kTileSize * kTileSize]; // z_w as 24-bit unorm
    alignas(64) std::uint32_t id[kTileSize * kTileSize];    // 1 + the triangle's index in the tile's list
    std::uint8_t rowCovered[kTileSize / 2]; // row pair [2i, 2i + 2) has a covered pixel: pass 2 skips the rest
    // Hierarchical z: per 16×16 block (row-major), a bound no stored depth of the block exceeds.
    // Depths only decrease under GL_LESS, so a bound stays true until the block is cleared;
    // a block wholly tested makes its bound exact again.
    static constexpr int kBlocksPerRow = kTileSize / 16;
    std::uint32_t blockMax[kBlocksPerRow * kBlocksPerRow];
};

// depth = 2^24 − 1 (the clear value 1.0), id = 0, no row covered.
void clearTile(TileBuffers& buffers);
// The same for buffers that clearTile cleared and the rasterizer then wrote.
void clearCoveredRows(TileBuffers& buffers);

// clearCoveredRows and then rasterizeTriangle(t, id, …, avx512 = true) in one, where t is the
// tile's first triangle and covers every pixel of the tile (a full-frame plane's): each row of
// depth and ids written once, neither cleared first nor read. Returns false, and leaves the
// buffers as they are, where t does not cover the whole tile. Call only where avx512Available().
bool startTileWithCoveringTriangle(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY,
                                   TileBuffers& buffers);
// Its AVX-512 part (rasterizer_avx512.cpp): t covers the tile.
void writeCoveringTriangleAvx512(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY, TileBuffers& buffers);

// z_w → the 24-bit unorm llvmpipe stores: round(clamp(z, 0, 1) · (2^24 − 1)), to nearest even
// (lp_bld_conv.c: lp_build_clamped_float_to_unsigned_norm for 24 bits).
std::uint32_t depthUnorm24(float z);

// Depth-tests the triangle's pixels inside tile (tileX, tileY) (pixel origin), writing `id`
// where it wins.
void rasterizeTriangle(const SetupTriangle& tri, std::uint32_t id, int tileX, int tileY, TileBuffers& buffers);
// The same with the AVX2 (and AVX-512) decision made once by the caller (the tile loop), not
// per triangle.
void rasterizeTriangle(const SetupTriangle& tri, std::uint32_t id, int tileX, int tileY, TileBuffers& buffers,
                       bool avx2, bool avx512 = false);

// The same for a triangle with `small` set, by rows with AVX2 (rasterizer_avx2.cpp): call only
// where avx2Available(). Bit-identical to the SSE2 path.
void rasterizeSmallTriangleAvx2(const SetupTriangle& tri, std::uint32_t id, int tileX, int tileY, TileBuffers& buffers);

// The same with AVX-512, one row of the bounds per vector (rasterizer_avx512.cpp): call only
// where avx512Available(). Bit-identical to the AVX2 path.
void rasterizeSmallTriangleAvx512(const SetupTriangle& tri, std::uint32_t id, int tileX, int tileY,
                                  TileBuffers& buffers);

// The 16×16 block at (x, y) that the edges in `partial` (a bit per edge) cross, E at its first
// pixel in e0, with AVX-512 (rasterizer_avx512.cpp): call only where avx512Available().
// Bit-identical to the SSE2 4×4 blocks.
void rasterizePartialBlockAvx512(const SetupTriangle& tri, std::uint32_t id, int x, int y, const std::int64_t e0[3],
                                 unsigned partial, int tileX, int tileY, TileBuffers& buffers);

// The depth test of columns x0..x1 and rows y0..y1 of the 16×16 block at column x (x0 ≥ x,
// x1 ≤ x + 15), all inside the triangle, with AVX-512 (rasterizer_avx512.cpp): call only where
// avx512Available(). Bit-identical to the SSE2 4×4 blocks.
// Returns the greatest depth of the tested pixels after the test.
std::uint32_t depthTestCoveredBlockAvx512(const SetupTriangle& tri, std::uint32_t id, int x, int x0, int x1, int y0,
                                          int y1, int tileX, int tileY, TileBuffers& buffers);

// Whether every pixel of the size×size region at (x, y) fails GL_LESS against depths ≤ most:
// the least z of the triangle's plane over the region, less a bound on the rounding of its
// per-pixel evaluation and conversion, is still ≥ most. Never true where it could be false.
bool regionHidden(const SetupTriangle& tri, int x, int y, int size, std::uint32_t most);

} // namespace phong::soft
