// Fragment stage, pass 2 of a tile: the chapter's fragment shader (shaders/phong.frag) run
// once per covered pixel, with the triangle that won the depth test.
//
// Consumes: the tile's id buffer (rasterizer.hpp), the tile's triangles and their vertices'
//           varyings, the materials, colour maps (through sampler.hpp) and lights.
// Produces: the tile's pixels in the framebuffer: shaded quads, the background elsewhere.
//
// Work goes by 2×2 quads at even (x, y) in GL window coordinates, as on a GPU: for each
// triangle present in a quad, its perspective-correct interpolants are evaluated at all 4
// pixel centres (helper pixels included), the colour map is sampled once per quad (one LOD
// from those 4 uvs), and the Phong model runs 4 pixels wide (simd.hpp), mirroring phong.hpp.
// Quads are shaded in batches of one object: 1 (SSE2), 2 (AVX2) or 4 (AVX-512). With AVX-512,
// 8×2 pixels that one triangle covers whole (most of a large triangle) are a span: shaded as
// 4 quads and stored without per-quad masks, up to 4 spans side by side in one call.
#pragma once

#include "soft/framebuffer.hpp"
#include "soft/pipeline.hpp"
#include "soft/primitive_assembly.hpp"
#include "soft/rasterizer.hpp"
#include "soft/shadow_sampler.hpp"

#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <memory>
#include <span>
#include <vector>

namespace phong::soft {

// A light as the fragment shader reads it, its directions normalized once.
struct ShadingLight {
    Light light;
    glm::vec3 l{0.0f};                 // directional: normalize(direction)
    glm::vec3 spotDir{0.0f};           // spot: normalize(spotDirection)
    const ShadowMap* shadow = nullptr; // issue 17: its shadow map where it casts (shadow_map.hpp)
};

// A material map as phong.frag samples it: a texture, or one constant texel when the map is
// 1×1 (every filter returns its texel) or absent (white, so that the factor stands alone).
struct MapShading {
    const Texture* texture = nullptr; // null: `constant`
    glm::vec3 constant{1.0f};
};

// One object's uniforms (phong.frag's material and its maps) and where its vertices are.
struct ObjectShading {
    const Mesh* mesh = nullptr;
    const VertexBuffer* vertices = nullptr;
    glm::mat4 world{1.0f};
    MapShading colourMap;   // md = texel.rgb × diffuse
    MapShading specularMap; // ms = texel.r × specular   (Fragment and Flat shading only)
    MapShading emissiveMap; // me = texel.rgb × emissive (Fragment and Flat shading only)
    Material material;
    bool twoSided = false;      // --two-sided, or the material is doubleSided (shading/faces.hpp)
    bool vertexColours = false; // md × v_colour (not in Shading::Vertex: there v_d holds the colour)
};

struct FrameShading {
    std::vector<ObjectShading> objects;
    std::vector<ShadingLight> lights;
    Shading shading = Shading::Fragment;
    bool blinn = false; // SpecularModel::Blinn (sidedness is per object: ObjectShading::twoSided)
    // The first varying the shader reads: the interpolant planes before it are never made (v_worldPos
    // where no light needs it, v_normal in flat shading, all but v_texCoord and after in Vertex
    // and None). The shader may still evaluate them (litColours' worldPos): stale, unused values.
    int firstVarying = 0;
    // The largest vertex stride (VertexBuffer::stride) of the frame's objects: the planes an
    // Interpolants slot holds (FragmentStage::slotAt).
    int stride = varying::uv + 2;
};

FrameShading frameShading(const Scene& scene, const RenderOptions& options, std::span<const VertexBuffer> vertices,
                          std::span<const Mesh* const> meshes);

// A triangle of the tile's list and the chunk that holds its clipper-made vertices.
struct TileTriangle {
    const SetupTriangle* triangle;
    const TriangleChunk* chunk;
};

// AVX-512 (fragment_stage_avx512.cpp): the covered pixels of quads of one object, packed 16 to
// a vector. Quads are interpolated, and their LOD found, 4 at a time as before (every pixel of
// a quad, helper pixels included); only the covered ones go on, packed, to the rest of the
// shader (normalize, the lights, the sampler's filtering, the stores), so a quad's uncovered
// pixels cost nothing there: on ~20-pixel triangles 39 % of the quads' lanes, on ~1-pixel ones
// 73 % (docs/design-notes.md, "Packed fragments"). Each value goes through the same operations
// as in a quad, so every pixel is bit for bit what the quad path makes of it.
struct PackedFragments {
    static constexpr int kValues = 14;   // s, t, n (3), v (3), worldPos (3), v_colour (3)
    static constexpr int kCapacity = 64; // < 32 waiting + 16 packed + 16 written past the last
    alignas(64) float value[kValues][kCapacity] = {};
    alignas(64) std::int32_t level[3][kCapacity] = {}, weight[3][kCapacity] = {}; // per map: the quad's mip
    alignas(64) std::int32_t pixel[kCapacity] = {}; // where each pixel's RGBA8 goes: target[pixel]
    int count = 0;
    std::uint16_t object = 0;
    // The Image's pixels (index: row-major, top row first), or --msaa 4's colour list (index:
    // 4 · pair + pixel, FragmentStage::shadeQuadList).
    std::uint32_t* target = nullptr;
};

// The quads of one row pair of a tile's id buffer, sorted out 8 at a time with AVX-512
// (fragment_stage_avx512.cpp: classifyRowPairAvx512): bit q of `empty` where no triangle won any
// of quad q's 4 pixels, of `uniform` where one triangle won all 4, and then id[q] its id (0
// elsewhere).
struct RowPairQuads {
    std::uint32_t empty = 0, uniform = 0;
    alignas(32) std::uint32_t id[kTileSize / 2] = {};
};

// Per-thread scratch: the interpolant planes of the tile's triangles, built when a triangle
// is first seen in pass 2 (most triangles of a dense mesh are never visible).
class FragmentStage {
  public:
    // Returns the pixels it shaded: those of the tile inside the image that a triangle won
    // (RenderStats::fragmentsShaded), counted as the row pairs are scanned.
    std::uint32_t shadeTile(const FrameShading& frame, std::span<const TileTriangle> triangles,
                            const TileBuffers& buffers, int tileX, int tileY, const Framebuffer& fb);

    // Issue 17, --msaa 4 (fragment_stage_msaa.cpp): a triangle present in a quad, the quad at
    // (x, y) (GL window coordinates, even) and its triangle triangles[id − 1].
    struct MsaaQuad {
        std::uint32_t id;
        int x, y;
        unsigned lanes = 0xF; // the pixels some sample of which the triangle holds
    };
    // Shades the pixels of each MsaaQuad into rgba[4j + i], pixel i in storeQuad's lane order, as
    // RGBA8 with the framebuffer's conversion: at least those of its `lanes` (with AVX-512 only
    // those, packed; otherwise all 4, the helper pixels too). `rgba` has room for
    // 4 · (quads.size() + 3) values: a short last batch writes 4 quads' worth. Called after
    // shadeTile on the same tile and triangles, whose interpolants it reuses.
    void shadeQuadList(const FrameShading& frame, std::span<const TileTriangle> triangles,
                       std::span<const MsaaQuad> quads, std::uint32_t* rgba);

    // The per-triangle fields first, beside 1/w. A tile's are stored packed (slotAt): each slot
    // holds the planes below the frame's stride, and the next slot begins where the frame's
    // planes end, over the rest of this one — so an Interpolants is never copied whole, and only
    // its fields and planes below the stride are written. (Shading::Fragment's 11 planes: 164
    // bytes a triangle instead of 308; a tile of 1-pixel triangles holds some 4,000 of these.)
    struct Interpolants {
        Plane oneOverW;
        bool front = true;
        std::uint16_t object = 0;
        glm::vec3 flatNormal{0.0f};
        Plane attribute[varying::max]; // attribute / w
        // planeAt (fragment_shader.hpp) loads a plane's a0, dadx, dady as 4 floats: the last
        // attribute's fourth is this one, inside the object (an Interpolants at the end of its
        // vector would otherwise be read past).
        float tail = 0.0f;
    };

    // One triangle's pixels in one quad.
    struct QuadJob {
        const Interpolants* in = nullptr;
        int x = 0, y = 0;
        unsigned lanes = 0;
        std::int32_t pair = -1; // --msaa 4: the MsaaQuad's index in shadeQuadList's list
    };

  private:
    void shade(const FrameShading& frame, const Framebuffer& fb, const QuadJob& job);
    void flushPending(const FrameShading& frame, const Framebuffer& fb);
    // shadeQuadList's batches: `list` its colours, `rgba` the pending batch's first.
    void flushList(const FrameShading& frame, std::uint32_t* list, std::uint32_t* rgba);
    // The id of the triangle that covers all 8×2 pixels from tile-local (lx, ly), else 0.
    static std::uint32_t spanId(const TileBuffers& buffers, int lx, int ly);
    std::uint32_t shadeRowPair(const FrameShading& frame, std::span<const TileTriangle> triangles,
                               const TileBuffers& buffers, int ly, int w, int tileX, int tileY, const Framebuffer& fb);
    // shadeRowPair with AVX-512: its quads sorted out first (RowPairQuads), so that empty and
    // uniform ones skip the per-pixel comparisons.
    std::uint32_t shadeRowPairAvx512(const FrameShading& frame, std::span<const TileTriangle> triangles,
                                     const TileBuffers& buffers, int ly, int w, int tileX, int tileY,
                                     const Framebuffer& fb);
    // One quad's triangles, pixel by pixel: its jobs and its background. Returns its pixels shaded.
    std::uint32_t shadeMixedQuad(const FrameShading& frame, std::span<const TileTriangle> triangles,
                                 const std::uint32_t ids[4], int x, int y, const Framebuffer& fb);
    // Triangle triangles[index]'s interpolants: built on first sight (build), then its slot's.
    const Interpolants& interpolants(const FrameShading& frame, const TileTriangle& t, std::uint32_t index) {
        const std::uint32_t slot = slot_[index];
        return slot ? slotAt(slot - 1) : build(frame, t, index);
    }
    const Interpolants& build(const FrameShading& frame, const TileTriangle& t, std::uint32_t index);
    // Builds the interpolants of every triangle that a shaded pixel of the tile (rows [0, h))
    // shows, one after another, before any is shaded.
    void prebuildInterpolants(const FrameShading& frame, std::span<const TileTriangle> triangles,
                              const TileBuffers& buffers, int h);

    // Slots in the order triangles are first seen, not by id: the visible triangles' planes lie
    // together (a dense mesh's ids are half hidden back faces, or more), so a tile's writes stay
    // within fewer cache lines and stream, instead of spreading over 300 bytes × every id.
    // Slot i of the tile's interpolants: slotWords_ 4-byte words from cache_'s word i · slotWords_.
    Interpolants& slotAt(std::uint32_t i) {
        return *reinterpret_cast<Interpolants*>(cache_.data() + std::size_t(i) * slotWords_);
    }
    std::vector<std::uint32_t> cache_;
    std::size_t slotWords_ = sizeof(Interpolants) / 4;
    std::vector<std::uint32_t> slot_; // per triangle of the tile: 1 + its slot in cache_, 0 until seen
    std::uint32_t slots_ = 0;
    std::vector<std::uint8_t> shown_;         // prebuildInterpolants: per id (0: none), whether a pixel shows it
    std::unique_ptr<PackedFragments> packed_; // AVX-512: made on first use
    QuadJob pending_[8];                      // quads of one object waiting for a full batch (2 batches with AVX-512)
    RowPairQuads rowPair_;                    // shadeRowPairAvx512's classification
    int pendingCount_ = 0;
    int batch_ = 1; // quads per shader call: 1, 2 or 4
};

// The fragment shader for one quad of one triangle, SSE2 build (exposed for tests).
QuadColour shadeQuad(const FrameShading& frame, const FragmentStage::Interpolants& in, int x, int y);

// Whether the fragment stage uses the AVX2 + FMA shader: the CPU has both and no test has
// asked for SSE2 (then description() says "avx2").
bool avx2Available();
// For tests that compare the two builds of the fragment shader: true forces SSE2.
void forceSse2ForTesting(bool force);
// Whether the fragment stage also uses the AVX-512 shader, sampler and span stores: the CPU has
// AVX-512 F, DQ, BW, VL and CD (every AVX-512 CPU has CD), avx2Available(), and no test has asked for AVX2 only.
bool avx512Available();
// For tests that compare the AVX-512 and AVX2 paths: true turns AVX-512 off.
void forceAvx2ForTesting(bool force);
// The packed lanes' mip levels and weights for 4 quads' (s, t), as the AVX-512 fragment stage
// computes them in its own (FMA-contracted) file: for the test that they are the sampler's
// quadMipAvx512 bit for bit. Call only where avx512Available().
void packedQuadMipForTesting(const Texture& texture, const float* s, const float* t, std::int32_t level0[16],
                             std::int32_t weight[16]);
// For the test that the AVX2 interpolant planes are the SSE2 ones bit for bit: true builds them
// with SSE2 while the shader stays as it is.
void forceSse2PlanesForTesting(bool force);

} // namespace phong::soft
