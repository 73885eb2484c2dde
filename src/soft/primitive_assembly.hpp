// Primitive assembly: the step between the vertex stage and setup that draw's pipeline
// runs per triangle — fetch three shaded vertices by index, drop triangles with NaN/Inf
// positions or entirely outside one frustum plane, send the rest through the clipper, and
// fan the clipped polygon into triangles for setup.
//
// Consumes: one object's shaded VertexBuffer and a range of its mesh's triangles.
// Produces: a TriangleChunk: SetupTriangles in submission order and the vertices the
//           clipper made (the binner then fills the chunk's bins).
#pragma once

#include "soft/pipeline.hpp"

#include <phong/mesh.hpp>
#include <phong/renderer.hpp>

namespace phong::soft {

struct TriangleChunk {
    std::vector<SetupTriangle> triangles;
    // Per triangle, the one tile its bounds lie in, or kManyTiles: what the binner reads,
    // written while the triangle is still in cache (a dense mesh's records are not, later).
    std::vector<std::uint32_t> tileOf;
    VertexBuffer clipped; // vertices referenced with kClipped
    // Bins (binner.hpp): triangles of tile t are binTriangles[binStart[t] .. binStart[t + 1]).
    std::vector<std::uint32_t> binStart;
    std::vector<std::uint32_t> binTriangles;
};

struct AssemblyInput {
    const Mesh* mesh = nullptr;
    const VertexBuffer* vertices = nullptr;
    std::uint16_t object = 0;
    int width = 1, height = 1;
    int tilesX = 1; // the binner's grid (binner.hpp)
    Cull cull = Cull::None;
    int samples = 1; // 4: setupTriangleMsaa's bounds, no pixel-centre rejection (issue 17)
};

constexpr std::uint32_t kManyTiles = 0xFFFFFFFFu;

// Assembles triangles [first, last) of the mesh into `chunk` (appending).
void assembleTriangles(const AssemblyInput& in, std::size_t first, std::size_t last, TriangleChunk& chunk);

} // namespace phong::soft
