// The data that flows between the soft back end's stages, in the order of the chapter's
// pipeline diagram:
//
//   vertex_stage → clipper (primitive assembly, clipping, viewport) → setup → binner
//     → rasterizer (hidden surface: depth + triangle id per tile) → fragment_stage → framebuffer
//
// Coordinates after the viewport transform are GL window coordinates: y = 0 is the bottom
// row, exactly as the gl back end rasterizes into its FBO (the framebuffer flips at the end).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace phong::soft {

// Tiles of 64×64 pixels, as llvmpipe's TILE_SIZE: one tile's depth, id and colour fit in L2.
constexpr int kTileOrder = 6;
constexpr int kTileSize = 1 << kTileOrder;

// 8 sub-pixel bits (llvmpipe's FIXED_ORDER).
constexpr int kFixedOrder = 8;
constexpr int kFixedOne = 1 << kFixedOrder;

// Where each varying lives in a vertex's float array (the `out` variables of phong.vert).
namespace varying {
constexpr int worldPos = 0; // v_worldPos
constexpr int normal = 3;   // v_normal
constexpr int view = 6;     // v_view
constexpr int uv = 9;       // v_texCoord
constexpr int d = 11;       // v_d      (Shading::Vertex)
constexpr int s = 14;       // v_s
constexpr int dBack = 17;   // v_dBack  (Shading::Vertex with twoSided)
constexpr int sBack = 20;   // v_sBack
constexpr int max = 23;
// v_colour (a mesh with vertex colours): in every shading but Vertex, right after v_texCoord,
// where v_d would be; Shading::Vertex folds the colour into v_d in the vertex stage instead.
constexpr int colour = 11;
} // namespace varying

// gl_Position and what draw's post-vertex-shader step (draw_pt_post_vs.c) derives from it.
struct VertexPosition {
    glm::vec4 clip{0.0f};   // gl_Position
    glm::vec4 window{0.0f}; // x_w, y_w, z_w, 1/w — meaningful when clipMask == 0
    std::uint32_t clipMask = 0; // bit i: outside clip plane i (clipper.hpp's plane order); kNonFinite
};

// clipMask's bit for a gl_Position with a NaN or infinite coordinate: primitive assembly drops
// every triangle that uses such a vertex, testing it once per vertex rather than per triangle.
constexpr std::uint32_t kNonFinite = 1u << 31;

// Vertices with their varyings, `stride` floats each (11, 14 with v_colour, 17 or 23: only what
// the shading needs).
struct VertexBuffer {
    int stride = varying::uv + 2;
    std::vector<VertexPosition> positions;
    std::vector<float> varyings;

    std::size_t size() const { return positions.size(); }
    const float* varyingsOf(std::size_t i) const { return varyings.data() + i * std::size_t(stride); }
    float* varyingsOf(std::size_t i) { return varyings.data() + i * std::size_t(stride); }
    void resize(std::size_t n) {
        positions.resize(n);
        varyings.resize(n * std::size_t(stride));
    }
};

// A vertex reference inside a triangle chunk: an object's vertex, or (kClipped set) one the
// clipper made, in the chunk's own VertexBuffer.
constexpr std::uint32_t kClipped = 0x80000000u;

// E(x, y) = c − dcdx·x + dcdy·y at the centre of pixel (x, y); inside when E > 0.
// dcdx and dcdy are already scaled by kFixedOne (lp_setup_tri.c's plane[i] layout).
struct EdgeFunction {
    std::int64_t c = 0;
    std::int32_t dcdx = 0;
    std::int32_t dcdy = 0;
};

// As lp_rast_tri_tmp.h (RASTER_64) does, E − 1 and the steps drop their 8 zero low bits so
// the per-pixel sums fit 32 bits: sign(E − 1 + n·dcdx) = sign(((E − 1) >> 8) + n·(dcdx >> 8)),
// so E > 0 exactly where the reduced value is ≥ 0. Exact near small triangles. (Internal
// linkage: the SSE2 and AVX2 translation units each keep their own copy.)
static constexpr std::int32_t reducedEdge(std::int64_t e) { return std::int32_t((e - 1) >> kFixedOrder); }

// a(x, y) = a0 + dadx·x + dady·y at the centre of pixel (x, y) (pixel centres are integers
// after setup's half-pixel offset, as llvmpipe's a0 is).
struct Plane {
    float a0 = 0.0f;
    float dadx = 0.0f;
    float dady = 0.0f;
    float at(float x, float y) const { return a0 + dadx * x + dady * y; }
};

// What setup hands the binner and the rasterizer: the coverage and depth of one triangle.
struct SetupTriangle {
    EdgeFunction edge[3];
    Plane z;                       // z_w, linear in window space
    std::int16_t minX, minY, maxX, maxY; // inclusive pixel bounds, inside the framebuffer
    std::uint32_t vertex[3];       // in setup's winding; kClipped marks clipper-made vertices
    std::uint32_t primitive;       // the triangle's index in its mesh
    std::uint16_t object;          // index into Scene::objects
    std::uint8_t front;            // counter-clockwise in GL window coordinates
    std::uint8_t small;            // fits a 16×16 pixel box: 32-bit edge evaluation suffices
};

} // namespace phong::soft
