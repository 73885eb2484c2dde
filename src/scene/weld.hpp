// Seam welding: consumes a mesh and the vertices that lie on patch borders; produces the same
// mesh with coincident border vertices snapped to one bit-identical position (so that the
// rasterizer sees one shared edge and no pixel cracks open between patches) and, where their
// normals agree, one shared averaged normal (so that no crease shows where there is none).
#pragma once

#include <phong/mesh.hpp>

#include <cstdint>
#include <span>

namespace phong {

struct WeldOptions {
    float tolerance = 1e-4f;  // object-space distance under which two vertices are one point
    float smoothCos = 0.866f; // normals closer than 30° are averaged; wider angles are creases
};

// Vertices keep their own index, uv and colour (two coincident corners of different colours
// stay two vertices): only positions and normals change. Returns the
// number of vertices whose position was moved onto another's.
std::size_t weldCoincidentVertices(Mesh& mesh, std::span<const std::uint32_t> candidates, WeldOptions options = {});

} // namespace phong
