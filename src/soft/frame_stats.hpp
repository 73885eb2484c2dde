// The soft back end's frame counters (RenderStats of include/phong/renderer.hpp): consumes a
// tile's buffers after pass 1 and the frame's triangle chunks; produces the counts. Each
// thread counts its own tiles into its own scratch and the frame sums them at the end, so
// nothing is shared per fragment.
#pragma once

#include "soft/primitive_assembly.hpp"
#include "soft/rasterizer.hpp"

#include <phong/renderer.hpp>

#include <cstdint>
#include <span>

namespace phong::soft {

// Pixels of the tile a triangle won: the fragments pass 2 shades, once each. Only the row
// pairs the rasterizer marked are read (the rest hold id 0).
inline std::uint32_t coveredPixels(const TileBuffers& buffers) {
    std::uint32_t n = 0;
    for (int pair = 0; pair < kTileSize / 2; ++pair) {
        if (!buffers.rowCovered[pair]) continue;
        const std::uint32_t* id = &buffers.id[std::size_t(pair) * 2 * kTileSize];
        for (int i = 0; i < 2 * kTileSize; ++i) n += id[i] != 0 ? 1u : 0u;
    }
    return n;
}

// trianglesRasterized and tileTriangles of the frame's chunks (fragmentsShaded is summed
// from the threads' counts; trianglesIn from the meshes).
inline void countTriangles(std::span<const TriangleChunk> chunks, RenderStats& stats) {
    for (const TriangleChunk& chunk : chunks) {
        stats.trianglesRasterized += chunk.triangles.size();
        stats.tileTriangles += chunk.binTriangles.size();
    }
}

} // namespace phong::soft
