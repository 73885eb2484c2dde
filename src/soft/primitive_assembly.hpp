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

#include <memory>
#include <utility>
#include <vector>

namespace phong::soft {

// An allocator whose new elements start unwritten (SetupTriangle is an aggregate, an
// implicit-lifetime type): primitive assembly grows `triangles` by a batch and lets setup
// write each record in place, with stores of each field's own size, never read back.
template <class T> struct UnwrittenAllocator : std::allocator<T> {
    template <class U> struct rebind { using other = UnwrittenAllocator<U>; };
    UnwrittenAllocator() = default;
    template <class U> UnwrittenAllocator(const UnwrittenAllocator<U>&) noexcept {}
    template <class U> void construct(U*) noexcept {}
    template <class U, class... A> void construct(U* p, A&&... a) {
        ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
    }
};

struct TriangleChunk {
    std::vector<SetupTriangle, UnwrittenAllocator<SetupTriangle>> triangles;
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
