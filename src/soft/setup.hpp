// Triangle setup, after llvmpipe's lp_setup_tri.c: it *builds* what the rasterizer consumes.
//
// Consumes: a triangle's three window-space vertices (x_w, y_w, z_w, 1/w) in GL window
//           coordinates, and the cull mode.
// Produces: a SetupTriangle — vertices snapped to 8 sub-pixel bits, 64-bit edge functions
//           with the fill rule folded in, the pixel bounding box, the z_w plane — or nothing
//           when the triangle is culled, has zero area, or misses the framebuffer.
//           And, for the fragment stage, the float plane equations of any attribute.
#pragma once

#include "soft/pipeline.hpp"

#include <phong/renderer.hpp>

namespace phong::soft {

// Snapped positions stay within [−64, 16448] px: the clipper keeps vertices inside the
// viewport (≤ 16384 px), so edge deltas × 256 fit int32 as lp_rast_plane's dcdx does.
// Setup drops a triangle with a vertex outside (or NaN).
constexpr float kMinCoord = -64.0f;
constexpr float kMaxCoord = 16448.0f;

// Sets up `out.edge`, `out.z`, the bounds and `out.front`; `order` receives the vertex
// permutation setup rasterizes with (llvmpipe turns clockwise triangles by swapping v0, v1).
bool setupTriangle(const glm::vec4 window[3], Cull cull, int width, int height, SetupTriangle& out, int order[3]);

// Samples lie at most 96/256 px (0.375) from the pixel centre on each axis (issue 17).
constexpr int kSampleReach = 96;

// setupTriangle for 4× multisampling (issue 17): the same edges, z plane and front, but bounds
// that hold every pixel whose sample positions (msaa_samples.hpp, within ±0.375 px of the
// centre) the triangle may cover, no rejection of triangles that miss every pixel centre, and
// `small` only where those wider bounds still fit the small-triangle rasterizers (16 px).
bool setupTriangleMsaa(const glm::vec4 window[3], Cull cull, int width, int height, SetupTriangle& out, int order[3]);

// setupTriangle for 8 triangles at once with AVX2 (setup_avx2.cpp; call only where
// avx2Available()): bit i of the result is set where triangle i is kept, and then order[i] and
// out[k], k the number of kept triangles before i, are exactly what setupTriangle gives (the
// kept ones packed in lane order). Only edge, z, the bounds, front and small are written, as
// by setupTriangle. With msaa, likewise exactly what setupTriangleMsaa gives.
unsigned setupTrianglesAvx2(const glm::vec4 (*window)[3], Cull cull, int width, int height, SetupTriangle out[8],
                            int order[8][3], bool msaa = false);

// setupTrianglesAvx2 for 16 triangles at once with AVX-512 (setup_avx512.cpp; call only where
// avx512Available()): window holds 16 triangles, of which the first `count` (1 to 16) are set
// up as setupTrianglesAvx2 would, bit i of the result and out and order as it gives them; the
// lanes from `count` on are never kept.
unsigned setupTrianglesAvx512(const glm::vec4 (*window)[3], int count, Cull cull, int width, int height,
                              SetupTriangle out[16], int order[16][3], bool msaa = false);

// The shared part of every attribute plane of one triangle (lp_state_setup.c's dx01, dy20,
// 1/area), from the float window coordinates with llvmpipe's half-pixel offset.
struct PlaneSetup {
    float x0 = 0.0f, y0 = 0.0f;
    float dx01 = 0.0f, dy01 = 0.0f, dx20 = 0.0f, dy20 = 0.0f;
    float oneOverArea = 0.0f;
};

// Inline: the fragment stage calls both once per visible triangle. (Every file that includes
// this header is compiled without FMA, so no caller can contract these operations.)
inline PlaneSetup planeSetup(const glm::vec4& w0, const glm::vec4& w1, const glm::vec4& w2) {
    PlaneSetup s;
    s.x0 = w0.x - 0.5f;
    s.y0 = w0.y - 0.5f;
    s.dx01 = w0.x - w1.x;
    s.dy01 = w0.y - w1.y;
    s.dx20 = w2.x - w0.x;
    s.dy20 = w2.y - w0.y;
    s.oneOverArea = 1.0f / (s.dx01 * s.dy20 - s.dx20 * s.dy01);
    return s;
}

// The plane through (vertex i, a_i): linear in window space.
inline Plane makePlane(const PlaneSetup& s, float a0, float a1, float a2) {
    float da01 = a0 - a1, da20 = a2 - a0;
    Plane p;
    p.dadx = (da01 * s.dy20 - s.dy01 * da20) * s.oneOverArea;
    p.dady = (da20 * s.dx01 - s.dx20 * da01) * s.oneOverArea;
    p.a0 = a0 - (p.dadx * s.x0 + p.dady * s.y0);
    return p;
}

} // namespace phong::soft
