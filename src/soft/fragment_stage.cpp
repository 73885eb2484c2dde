// Fragment stage: pass 2 of a tile — walk its 2×2 quads (fragment_stage_rows.cpp), build each
// visible triangle's interpolants once, and run phong.frag (fragment_shader.hpp) on one quad at
// a time with SSE2, two at a time with AVX2 + FMA (fragment_stage_avx2.cpp), or four at a time
// and by whole 8×2 spans with AVX-512 (fragment_stage_avx512.cpp), where the CPU has them.
#include "soft/fragment_stage.hpp"

#include "shading/faces.hpp"
#include "shading/phong.hpp"
#include "soft/fragment_shader.hpp"
#include "soft/prefetch.hpp"
#include "soft/setup.hpp"

#include <phong/error.hpp>

#include <atomic>
#include <cstddef>

namespace phong::soft {

using namespace simd;

namespace {

// Tiles with this many triangles or more build their visible triangles' interpolants up front:
// independent of each other, their chains of dependent operations (a division each) overlap,
// where built on first sight each waited for the one before.
constexpr std::size_t kPrebuiltFrom = 64;

// A null map samples as white (whiteTexture), whose constant texel is exactly 1.
MapShading mapShading(const std::shared_ptr<const Texture>& map) {
    MapShading m;
    if (!map) return m;
    if (map->levels.empty() || map->levels[0].empty()) throw backendError("soft: texture '" + map->name + "' is empty");
    const Image& base = map->levels[0];
    if (base.width == 1 && base.height == 1) { // every filter of a 1×1 map returns its texel
        for (int i = 0; i < 3; ++i) m.constant[i] = float(base.pixels[std::size_t(i)]) / 255.0f;
        return m;
    }
    m.texture = map.get();
    return m;
}

ObjectShading objectShading(const Object& object, const VertexBuffer& vertices, const Mesh& mesh,
                            const RenderOptions& options) {
    ObjectShading o;
    o.twoSided = shading::litTwoSided(object.material, options);
    o.vertexColours = options.shading != Shading::Vertex && shading::hasVertexColours(mesh, "soft");
    o.mesh = &mesh;
    o.vertices = &vertices;
    o.world = object.world;
    o.material = object.material;
    o.colourMap = mapShading(object.material.diffuseMap);
    o.specularMap = mapShading(object.material.specularMap);
    o.emissiveMap = mapShading(object.material.emissiveMap);
    return o;
}

// Position and varyings of a triangle's vertex, wherever it lives.
struct VertexRef {
    const VertexPosition* position;
    const float* varyings;
};

VertexRef vertexRef(const ObjectShading& o, const TriangleChunk& chunk, std::uint32_t ref) {
    const VertexBuffer& vb = (ref & kClipped) ? chunk.clipped : *o.vertices;
    std::uint32_t i = ref & ~kClipped;
    return {&vb.positions[i], vb.varyingsOf(i)};
}

// phong::shading::flatNormal of the mesh triangle's world-space corners, computed as the gl
// back end computes them: vec3(worldMat · vec4(p, 1)) with glm.
glm::vec3 flatNormalOf(const ObjectShading& o, std::uint32_t primitive) {
    glm::vec3 w[3];
    for (int i = 0; i < 3; ++i)
        w[i] = glm::vec3(o.world * glm::vec4(o.mesh->positions[o.mesh->indices[3 * primitive + std::size_t(i)]], 1.0f));
    return shading::flatNormal(w[0], w[1], w[2]);
}

// makePlane (setup.hpp) for every varying of a triangle, 4 at a time: the same float
// operations in the same order, lane by lane, so each plane is bit-identical to makePlane's.
// (One call per varying and triangle showed in profiles of dense meshes.)
static_assert(sizeof(Plane) == 3 * sizeof(float));

// The 4 varyings from `k` of a vertex (zero past `stride`), read where they lie: the last group
// is loaded from stride − 4 (every stride is ≥ 11) and shifted down, so nothing past the
// vertex is read. (A memcpy of each vertex into a padded array was a libc call per vertex.)
__m128 varyingGroup(const float* a, int k, int stride) {
    if (k + 4 <= stride) return _mm_loadu_ps(a + k);
    const __m128i last = _mm_castps_si128(_mm_loadu_ps(a + stride - 4));
    switch (stride - k) {
    case 3:
        return _mm_castsi128_ps(_mm_srli_si128(last, 4));
    case 2:
        return _mm_castsi128_ps(_mm_srli_si128(last, 8));
    default:
        return _mm_castsi128_ps(_mm_srli_si128(last, 12));
    }
}

// Plane `i` from lanes 0–2 of `row`: 16-byte stores whose fourth lane the next plane's store
// overwrites, except for the last plane.
void storePlane(Plane* out, __m128 row, bool last) {
    float* p = &out->a0;
    if (!last) return _mm_storeu_ps(p, row);
    _mm_storel_pi(reinterpret_cast<__m64*>(p), row);
    _mm_store_ss(p + 2, _mm_movehl_ps(row, row));
}

void makeAttributePlanes(const PlaneSetup& s, const VertexRef v[3], int first, int stride, Plane out[varying::max]) {
    const __m128 w[3] = {_mm_set1_ps(v[0].position->window.w), _mm_set1_ps(v[1].position->window.w),
                         _mm_set1_ps(v[2].position->window.w)};
    const __m128 dx01 = _mm_set1_ps(s.dx01), dy01 = _mm_set1_ps(s.dy01), dx20 = _mm_set1_ps(s.dx20),
                 dy20 = _mm_set1_ps(s.dy20), oneOverArea = _mm_set1_ps(s.oneOverArea), x0 = _mm_set1_ps(s.x0),
                 y0 = _mm_set1_ps(s.y0);
    for (int k = first; k < stride; k += 4) {
        const __m128 a0 = _mm_mul_ps(varyingGroup(v[0].varyings, k, stride), w[0]);
        const __m128 a1 = _mm_mul_ps(varyingGroup(v[1].varyings, k, stride), w[1]);
        const __m128 a2 = _mm_mul_ps(varyingGroup(v[2].varyings, k, stride), w[2]);
        const __m128 da01 = _mm_sub_ps(a0, a1), da20 = _mm_sub_ps(a2, a0);
        __m128 dadx = _mm_mul_ps(_mm_sub_ps(_mm_mul_ps(da01, dy20), _mm_mul_ps(dy01, da20)), oneOverArea);
        __m128 dady = _mm_mul_ps(_mm_sub_ps(_mm_mul_ps(da20, dx01), _mm_mul_ps(dx20, da01)), oneOverArea);
        __m128 a0Plane = _mm_sub_ps(a0, _mm_add_ps(_mm_mul_ps(dadx, x0), _mm_mul_ps(dady, y0)));
        __m128 unused = _mm_setzero_ps();
        _MM_TRANSPOSE4_PS(a0Plane, dadx, dady, unused); // now plane k + i = lanes 0..2 of the i-th
        const __m128 rows[4] = {a0Plane, dadx, dady, unused};
        for (int i = 0; i < 4 && k + i < stride; ++i) storePlane(&out[k + i], rows[i], k + i + 1 == stride);
    }
}

// makeAttributePlanes with AVX2 (no FMA: nothing can be contracted), 8 varyings at a time where 8
// are left, the same operations lane by lane, so the same bits; the rest 4 at a time as above.
// (Fragment shading's 8 varyings from v_normal are one group, not two; with buildAvx2 below the
// 1-pixel grid's frame is 2–6 % shorter: docs/design-notes.md, "interpolant planes".)
__attribute__((target("avx2"))) void makeAttributePlanesAvx2(const PlaneSetup& s, const VertexRef v[3], int first,
                                                             int stride, Plane out[varying::max]) {
    const __m256 w[3] = {_mm256_set1_ps(v[0].position->window.w), _mm256_set1_ps(v[1].position->window.w),
                         _mm256_set1_ps(v[2].position->window.w)};
    const __m256 dx01 = _mm256_set1_ps(s.dx01), dy01 = _mm256_set1_ps(s.dy01), dx20 = _mm256_set1_ps(s.dx20),
                 dy20 = _mm256_set1_ps(s.dy20), oneOverArea = _mm256_set1_ps(s.oneOverArea), x0 = _mm256_set1_ps(s.x0),
                 y0 = _mm256_set1_ps(s.y0);
    int k = first;
    for (; k + 8 <= stride; k += 8) {
        const __m256 a0 = _mm256_mul_ps(_mm256_loadu_ps(v[0].varyings + k), w[0]);
        const __m256 a1 = _mm256_mul_ps(_mm256_loadu_ps(v[1].varyings + k), w[1]);
        const __m256 a2 = _mm256_mul_ps(_mm256_loadu_ps(v[2].varyings + k), w[2]);
        const __m256 da01 = _mm256_sub_ps(a0, a1), da20 = _mm256_sub_ps(a2, a0);
        const __m256 dadx =
            _mm256_mul_ps(_mm256_sub_ps(_mm256_mul_ps(da01, dy20), _mm256_mul_ps(dy01, da20)), oneOverArea);
        const __m256 dady =
            _mm256_mul_ps(_mm256_sub_ps(_mm256_mul_ps(da20, dx01), _mm256_mul_ps(dx20, da01)), oneOverArea);
        const __m256 a0Plane = _mm256_sub_ps(a0, _mm256_add_ps(_mm256_mul_ps(dadx, x0), _mm256_mul_ps(dady, y0)));
        // In-lane 4×4 transposes: row i holds plane k + i low, k + 4 + i high.
        const __m256 zero = _mm256_setzero_ps();
        const __m256 t0 = _mm256_unpacklo_ps(a0Plane, dadx), t1 = _mm256_unpackhi_ps(a0Plane, dadx);
        const __m256 t2 = _mm256_unpacklo_ps(dady, zero), t3 = _mm256_unpackhi_ps(dady, zero);
        const __m256 rows[4] = {_mm256_shuffle_ps(t0, t2, 0x44), _mm256_shuffle_ps(t0, t2, 0xEE),
                                _mm256_shuffle_ps(t1, t3, 0x44), _mm256_shuffle_ps(t1, t3, 0xEE)};
        for (int i = 0; i < 4; ++i) storePlane(&out[k + i], _mm256_castps256_ps128(rows[i]), false);
        for (int i = 0; i < 4; ++i)
            storePlane(&out[k + 4 + i], _mm256_extractf128_ps(rows[i], 1), k + 4 + i + 1 == stride);
    }
    if (k < stride) makeAttributePlanes(s, v, k, stride, out);
}

} // namespace

FrameShading frameShading(const Scene& scene, const RenderOptions& options, std::span<const VertexBuffer> vertices,
                          std::span<const Mesh* const> meshes) {
    FrameShading f;
    f.shading = options.shading;
    f.blinn = options.specular == SpecularModel::Blinn;
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        f.objects.push_back(objectShading(scene.objects[i], vertices[i], *meshes[i], options));
    for (const Light& light : scene.lights)
        f.lights.push_back({light, glm::normalize(light.direction), glm::normalize(light.spotDirection)});
    for (const VertexBuffer& v : vertices) f.stride = std::max(f.stride, v.stride);
    // worldPos: point and spot lights, and shadows (their maps are attached after this, so any
    // light that may cast one counts).
    bool worldPos = false;
    for (const Light& light : scene.lights)
        worldPos = worldPos || light.type != LightType::Directional || light.castsShadow || options.shadows;
    if (f.shading == Shading::Fragment)
        f.firstVarying = worldPos ? 0 : varying::normal;
    else if (f.shading == Shading::Flat)
        f.firstVarying = worldPos ? 0 : varying::view;
    else
        f.firstVarying = varying::uv;
    return f;
}

// phong.frag's main() for the 4 pixels of the quad at (x, y): the SSE2 build of fragment_shader.hpp.
QuadColour shadeQuad(const FrameShading& frame, const FragmentStage::Interpolants& in, int x, int y) {
    QuadColour out[1];
    fragment::shadeQuads(frame, fragment::QuadBatch<F4>{{&in}, _mm_set1_epi32(x), _mm_set1_epi32(y)}, out);
    return out[0];
}

namespace {
std::atomic<bool> forcedSse2{false}, forcedAvx2{false}, forcedSse2Planes{false};
}

bool avx2Available() {
    static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return has && !forcedSse2.load(std::memory_order_relaxed);
}

void forceSse2ForTesting(bool force) { forcedSse2 = force; }

bool avx512Available() {
    static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                            __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
                            __builtin_cpu_supports("avx512cd");
    return has && avx2Available() && !forcedAvx2.load(std::memory_order_relaxed);
}

void forceAvx2ForTesting(bool force) { forcedAvx2 = force; }

void forceSse2PlanesForTesting(bool force) { forcedSse2Planes = force; }

namespace {

// A triangle's interpolants, built twice below: for SSE2 machines, and with AVX2 (VEX-encoded,
// so fewer register copies, and makeAttributePlanesAvx2 inlined) where avx2Available().
template <bool kAvx2>
[[gnu::always_inline]] inline void buildInterpolants(const FrameShading& frame, const TileTriangle& t,
                                                     FragmentStage::Interpolants& in) {
    const SetupTriangle& tri = *t.triangle;
    const ObjectShading& o = frame.objects[tri.object];
    VertexRef v[3];
    for (int i = 0; i < 3; ++i) v[i] = vertexRef(o, *t.chunk, tri.vertex[i]);
    const glm::vec4 &w0 = v[0].position->window, &w1 = v[1].position->window, &w2 = v[2].position->window;
    PlaneSetup s = planeSetup(w0, w1, w2);
    in.oneOverW = makePlane(s, w0.w, w1.w, w2.w);
    if constexpr (kAvx2)
        makeAttributePlanesAvx2(s, v, frame.firstVarying, o.vertices->stride, in.attribute);
    else
        makeAttributePlanes(s, v, frame.firstVarying, o.vertices->stride, in.attribute);
    in.front = tri.front != 0;
    in.object = tri.object;
    if (frame.shading == Shading::Flat) in.flatNormal = flatNormalOf(o, tri.primitive);
}

void buildSse2(const FrameShading& frame, const TileTriangle& t, FragmentStage::Interpolants& in) {
    buildInterpolants<false>(frame, t, in);
}

__attribute__((target("avx2"))) void buildAvx2(const FrameShading& frame, const TileTriangle& t,
                                               FragmentStage::Interpolants& in) {
    buildInterpolants<true>(frame, t, in);
}

// What buildInterpolants reads of t's vertices (their window positions and varyings from
// frame.firstVarying), into cache.
void prefetchVertices(const FrameShading& frame, const TileTriangle& t) {
    const SetupTriangle& tri = *t.triangle;
    const ObjectShading& o = frame.objects[tri.object];
    for (int i = 0; i < 3; ++i) {
        const VertexRef v = vertexRef(o, *t.chunk, tri.vertex[i]);
        __builtin_prefetch(&v.position->window);
        __builtin_prefetch(v.varyings + frame.firstVarying);
        __builtin_prefetch(v.varyings + o.vertices->stride - 1);
    }
}

// Rows y and y + 1 (GL window rows; the second only where rows > 1) of the image, w pixels from
// x, fetched for writing.
void prefetchRowPairForWriting(const Image& img, int x, int y, int w, int rows) {
    for (int r = 0; r < 2 && r < rows; ++r)
        prefetchRangeForWriting(img.at(x, img.height - 1 - (y + r)), std::size_t(w) * 4);
}

} // namespace

// The first sight of a triangle in the tile: its interpolants in the next slot.
const FragmentStage::Interpolants& FragmentStage::build(const FrameShading& frame, const TileTriangle& t,
                                                        std::uint32_t index) {
    const std::uint32_t slot = slot_[index] = ++slots_;
    Interpolants& in = slotAt(slot - 1);
    const bool avx2 = batch_ > 1 && !forcedSse2Planes.load(std::memory_order_relaxed); // batch_ > 1: avx2Available()
    (avx2 ? buildAvx2 : buildSse2)(frame, t, in);
    return in;
}

void FragmentStage::prebuildInterpolants(const FrameShading& frame, std::span<const TileTriangle> triangles,
                                         const TileBuffers& buffers, int h) {
    shown_.assign(triangles.size() + 1, 0);
    for (int ly = 0; ly < h; ly += 2) {
        if (!buffers.rowCovered[ly >> 1]) continue;
        const std::uint32_t* ids = &buffers.id[ly * kTileSize];
        for (int i = 0; i < 2 * kTileSize; ++i) shown_[ids[i]] = 1;
    }
    // Each triangle's vertices are fetched a few shown triangles ahead: the builds then wait
    // for no load.
    constexpr std::size_t kAhead = 8;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        if (i + kAhead < triangles.size() && shown_[i + kAhead + 1]) prefetchVertices(frame, triangles[i + kAhead]);
        if (shown_[i + 1]) interpolants(frame, triangles[i], std::uint32_t(i));
    }
}

std::uint32_t FragmentStage::shadeTile(const FrameShading& frame, std::span<const TileTriangle> triangles,
                                       const TileBuffers& buffers, int tileX, int tileY, const Framebuffer& fb) {
    const Image& img = *fb.image;
    int w = std::min(kTileSize, img.width - tileX), h = std::min(kTileSize, img.height - tileY);
    if (triangles.empty()) {
        fillBackground(fb, tileX, tileY, w, h);
        return 0;
    }
    std::uint32_t shaded = 0;
    // Packed slots (slotAt): the frame's planes and the 4 bytes planeAt reads past the last; the
    // last slot's whole struct inside the vector.
    static_assert(alignof(Interpolants) == 4 && sizeof(Interpolants) % 4 == 0);
    slotWords_ = (offsetof(Interpolants, attribute) + sizeof(Plane) * std::size_t(frame.stride) + sizeof(float)) / 4;
    cache_.resize(std::max(cache_.size(), triangles.size() * slotWords_ + sizeof(Interpolants) / 4));
    slot_.assign(triangles.size(), 0), slots_ = 0;
    batch_ = avx512Available() ? 4 : avx2Available() ? 2 : 1;
    if (triangles.size() >= kPrebuiltFrom) prebuildInterpolants(frame, triangles, buffers, h);
    // A covered row pair's image lines are fetched for writing while the row pair before it is
    // shaded (prefetch.hpp): the full-frame lit plane 0.93× the time in the suite's turns.
    auto fetch = [&](int ly) {
        if (batch_ == 4 && ly < h && buffers.rowCovered[ly >> 1])
            prefetchRowPairForWriting(img, tileX, tileY + ly, w, h - ly);
    };
    fetch(0);
    for (int ly = 0; ly < h; ly += 2) {
        fetch(ly + 2);
        if (buffers.rowCovered[ly >> 1])
            shaded += batch_ == 4 ? shadeRowPairAvx512(frame, triangles, buffers, ly, w, tileX, tileY, fb)
                                  : shadeRowPair(frame, triangles, buffers, ly, w, tileX, tileY, fb);
        else
            fillBackground(fb, tileX, tileY + ly, w, 2);
    }
    flushPending(frame, fb);
    if (packed_) drainPackedAvx512(frame, *packed_);
    return shaded;
}

} // namespace phong::soft
