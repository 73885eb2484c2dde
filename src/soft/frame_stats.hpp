// The soft back end's frame counters (RenderStats of include/phong/renderer.hpp): consumes the
// frame's triangle chunks; produces the triangle counts. The fragments shaded are counted by the
// fragment stage as it scans each tile (FragmentStage::shadeTile's result); each thread sums its
// own tiles into its own scratch and the frame sums them at the end, so nothing is shared per
// fragment.
#pragma once

#include "soft/primitive_assembly.hpp"
#include "soft/rasterizer.hpp"

#include <phong/renderer.hpp>

#include <cstdint>
#include <span>

namespace phong::soft {

// trianglesRasterized and tileTriangles of the frame's chunks (fragmentsShaded is summed
// from the threads' counts; trianglesIn from the meshes).
inline void countTriangles(std::span<const TriangleChunk> chunks, RenderStats& stats) {
    for (const TriangleChunk& chunk : chunks) {
        stats.trianglesRasterized += chunk.triangles.size();
        stats.tileTriangles += chunk.binTriangles.size();
    }
}

} // namespace phong::soft
