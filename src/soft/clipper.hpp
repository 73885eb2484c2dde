// Clipper: primitive assembly and homogeneous clipping, after Mesa's draw module
// (draw_pipe_clip.c), which is what llvmpipe runs: llvmpipe asks for full clipping with no
// guard band (lp_context.c: draw_set_driver_clipping), so every triangle that crosses a
// frustum plane (x, y, z = ±w) is cut, and only triangles inside the viewport reach setup.
//
// Consumes: three vertices of a triangle (gl_Position, clip mask, varyings).
// Produces: a convex polygon of up to 9 vertices in clip space with window coordinates and
//           interpolated varyings — or nothing, when the triangle is outside or has a NaN/Inf.
#pragma once

#include "soft/pipeline.hpp"

#include <array>
#include <cmath>

namespace phong::soft {

constexpr int kMaxClipVertices = 3 + 6; // each of the 6 planes adds at most one vertex

struct ClipVertex {
    VertexPosition position;
    float varyings[varying::max];
};

struct ClipPolygon {
    std::array<ClipVertex, kMaxClipVertices> vertices;
    int count = 0;
};

// Cuts triangle (a, b, c) — each `stride` varyings — against the planes in `mask` (the OR of
// its vertices' clip masks), in draw's plane order. New vertices get window coordinates by
// draw's unfused divide and viewport. Returns false (count = 0) when nothing is left.
bool clipTriangle(const VertexPosition* const pos[3], const float* const vary[3], int stride, std::uint32_t mask,
                  int width, int height, ClipPolygon& out);

// True when every coordinate of gl_Position is finite (draw drops nothing itself; a NaN
// would poison the fixed-point snap, so the soft back end culls such triangles here).
inline bool finite(glm::vec4 c) {
    return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w);
}

} // namespace phong::soft
