// Binner: sorts one chunk's setup triangles into the 64×64 tiles their bounding boxes touch
// (llvmpipe's lp_setup_bin_triangle bins by bounding box the same way, minus its
// trivially-covered-tile shortcut, which the rasterizer's block descent makes up for).
//
// Consumes: a TriangleChunk's triangles, in submission order.
// Produces: the chunk's bins: for each tile the indices of its triangles, still in
//           submission order, so that walking chunks in order walks the draw in order —
//           whichever thread assembled which chunk.
#pragma once

#include "soft/primitive_assembly.hpp"

namespace phong::soft {

struct TileGrid {
    int width = 1, height = 1;    // framebuffer, pixels
    int tilesX = 1, tilesY = 1;
    int count() const { return tilesX * tilesY; }
};

TileGrid tileGrid(int width, int height);

void binChunk(const TileGrid& grid, TriangleChunk& chunk);

} // namespace phong::soft
