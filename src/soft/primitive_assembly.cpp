// Primitive assembly: unclipped triangles go straight to setup with the vertex stage's window
// coordinates; the others are clipped and fanned as draw_pipe_clip.c emits them.
#include "soft/primitive_assembly.hpp"

#include "soft/clipper.hpp"
#include "soft/fragment_stage.hpp" // avx2Available
#include "soft/prefetch.hpp"
#include "soft/setup.hpp"

#include <phong/error.hpp>

namespace phong::soft {

namespace {

// Appends a clipper-made vertex to the chunk; returns its kClipped reference.
std::uint32_t keep(const ClipVertex& v, VertexBuffer& clipped) {
    std::size_t i = clipped.size();
    clipped.positions.push_back(v.position);
    clipped.varyings.insert(clipped.varyings.end(), v.varyings, v.varyings + clipped.stride);
    return std::uint32_t(i) | kClipped;
}

// Completes a set-up triangle in its chunk with its vertex references (in setup's order), and
// notes its tile.
// Returns its tileOf entry.
[[gnu::always_inline]] inline std::uint32_t finishTriangle(const AssemblyInput& in, SetupTriangle& t,
                                                           const int order[3], const std::uint32_t ref[3],
                                                           std::uint32_t prim) {
    for (int i = 0; i < 3; ++i) t.vertex[i] = ref[order[i]];
    t.primitive = prim;
    t.object = in.object;
    const int tx = t.minX >> kTileOrder, ty = t.minY >> kTileOrder;
    const bool oneTile = tx == (t.maxX >> kTileOrder) && ty == (t.maxY >> kTileOrder);
    return oneTile ? std::uint32_t(ty * in.tilesX + tx) : kManyTiles;
}

void keepTriangle(const AssemblyInput& in, const SetupTriangle& t, const int order[3], const std::uint32_t ref[3],
                  std::uint32_t prim, TriangleChunk& chunk) {
    chunk.triangles.push_back(t);
    chunk.tileOf.push_back(finishTriangle(in, chunk.triangles.back(), order, ref, prim));
}

void setupAndKeep(const AssemblyInput& in, const glm::vec4 window[3], const std::uint32_t ref[3], std::uint32_t prim,
                  TriangleChunk& chunk) {
    SetupTriangle t;
    int order[3];
    const bool kept = in.samples > 1 ? setupTriangleMsaa(window, in.cull, in.width, in.height, t, order)
                                     : setupTriangle(window, in.cull, in.width, in.height, t, order);
    if (kept) keepTriangle(in, t, order, ref, prim, chunk);
}

// Unclipped triangles wait here for the vector setup, in groups of 16 with AVX-512
// (setup_avx512.cpp) or of 8 with AVX2 (setup_avx2.cpp). With AVX-512 a group that a clipped
// triangle cuts short, or the last one, still goes through the 16 lanes (the lane mask leaves
// the rest out) where it holds at least kMinLanes triangles; other short groups go through the
// scalar setup. The chunk keeps its triangles in submission order either way.
struct SetupBatch {
    // Fewer go one by one (a guess, not measured: short groups are rare in the meshes that
    // spend their time here).
    static constexpr int kMinLanes = 4;
    explicit SetupBatch(bool avx512) : wide(avx512), size(avx512 ? 16 : 8) {}
    const bool wide;
    const int size;
    glm::vec4 window[16][3] = {}; // the lanes from count on are read by the 16-lane setup, never kept
    std::uint32_t ref[16][3];
    std::uint32_t prim[16];
    int count = 0;

    void flush(const AssemblyInput& in, TriangleChunk& chunk) {
        if (count == size || (wide && count >= kMinLanes)) {
            // Setup writes the kept records straight into unwritten places at the chunk's end:
            // copied from a stack array instead, each record was reloaded in 16-byte pieces
            // over its fields' narrower stores, failed store forwards that led assembly's time.
            const std::size_t n = chunk.triangles.size();
            chunk.triangles.resize(n + std::size_t(count));
            // The next batch's records (prefetch.hpp), within the capacity a chunk keeps from frame
            // to frame: the teapot's geometry pass 0.75× the time in the suite's turns.
            if (wide && n + 2 * std::size_t(count) <= chunk.triangles.capacity())
                prefetchRangeForWriting(chunk.triangles.data() + n + count, std::size_t(count) * sizeof(SetupTriangle));
            int order[16][3];
            SetupTriangle* t = chunk.triangles.data() + n;
            const bool msaa = in.samples > 1;
            const unsigned kept =
                wide ? setupTrianglesAvx512(window, count, in.cull, in.width, in.height, t, order, msaa)
                     : setupTrianglesAvx2(window, in.cull, in.width, in.height, t, order, msaa);
            // tileOf grows once per batch and is written by index: a push_back per triangle
            // kept finishTriangle out of line, its capacity test and end pointer in memory.
            const unsigned keptCount = unsigned(__builtin_popcount(kept));
            const std::size_t m = chunk.tileOf.size();
            chunk.tileOf.resize(m + keptCount);
            std::uint32_t* tile = chunk.tileOf.data() + m;
            for (unsigned bits = kept; bits; bits &= bits - 1, ++t) {
                const int lane = __builtin_ctz(bits);
                *tile++ = finishTriangle(in, *t, order[lane], ref[lane], prim[lane]);
            }
            chunk.triangles.resize(n + keptCount);
        } else {
            for (int t = 0; t < count; ++t) setupAndKeep(in, window[t], ref[t], prim[t], chunk);
        }
        count = 0;
    }
};

bool validWindow(const glm::vec4& w) { return w.w > 0.0f && finite(w); }

void clipAndSetup(const AssemblyInput& in, const std::uint32_t idx[3], std::uint32_t mask, std::uint32_t prim,
                  TriangleChunk& chunk) {
    const VertexBuffer& vb = *in.vertices;
    const VertexPosition* pos[3];
    const float* vary[3];
    for (int i = 0; i < 3; ++i) pos[i] = &vb.positions[idx[i]], vary[i] = vb.varyingsOf(idx[i]);
    ClipPolygon poly;
    if (!clipTriangle(pos, vary, vb.stride, mask, in.width, in.height, poly)) return;
    for (int i = 0; i < poly.count; ++i)
        if (!validWindow(poly.vertices[std::size_t(i)].position.window)) return;
    std::uint32_t ref[kMaxClipVertices];
    for (int i = 0; i < poly.count; ++i) ref[i] = keep(poly.vertices[std::size_t(i)], chunk.clipped);
    // draw_pipe_clip.c emits the fan (v[i−1], v[i], v[0]).
    for (int i = 2; i < poly.count; ++i) {
        const int corner[3] = {i - 1, i, 0};
        glm::vec4 window[3];
        std::uint32_t r[3];
        for (int k = 0; k < 3; ++k) {
            window[k] = poly.vertices[std::size_t(corner[k])].position.window;
            r[k] = ref[corner[k]];
        }
        setupAndKeep(in, window, r, prim, chunk);
    }
}

} // namespace

void assembleTriangles(const AssemblyInput& in, std::size_t first, std::size_t last, TriangleChunk& chunk) {
    const VertexBuffer& vb = *in.vertices;
    const std::vector<std::uint32_t>& indices = in.mesh->indices;
    const bool batched = avx2Available();
    SetupBatch batch(avx512Available());
    for (std::size_t t = first; t < last; ++t) {
        const std::uint32_t idx[3] = {indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]};
        if (idx[0] >= vb.size() || idx[1] >= vb.size() || idx[2] >= vb.size()) [[unlikely]]
            throw backendError("soft: mesh '" + in.mesh->name + "' has an index out of range");
        const VertexPosition& a = vb.positions[idx[0]];
        const VertexPosition& b = vb.positions[idx[1]];
        const VertexPosition& c = vb.positions[idx[2]];
        const std::uint32_t mask = a.clipMask | b.clipMask | c.clipMask;
        if (mask & kNonFinite) continue;
        if (a.clipMask & b.clipMask & c.clipMask) continue; // all outside one plane
        if (mask) {
            batch.flush(in, chunk); // the triangles before it first
            clipAndSetup(in, idx, mask, std::uint32_t(t), chunk);
            continue;
        }
        if (batched) {
            const int k = batch.count++;
            batch.window[k][0] = a.window, batch.window[k][1] = b.window, batch.window[k][2] = c.window;
            for (int i = 0; i < 3; ++i) batch.ref[k][i] = idx[i];
            batch.prim[k] = std::uint32_t(t);
            if (batch.count == batch.size) batch.flush(in, chunk);
            continue;
        }
        const glm::vec4 window[3] = {a.window, b.window, c.window};
        setupAndKeep(in, window, idx, std::uint32_t(t), chunk);
    }
    batch.flush(in, chunk);
}

} // namespace phong::soft
