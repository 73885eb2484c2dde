// The soft back end: the chapter's pipeline on the CPU, one visible call per stage.
//
//   vertex stage      (per object, parallel over vertices)        vertex_stage.hpp
//   primitive assembly, clipping, setup, binning (parallel over chunks of triangles)
//                                                                 primitive_assembly.hpp, clipper.hpp, setup.hpp, binner.hpp
//   per tile (parallel over tiles):
//     rasterizer: depth test + triangle ids, in draw order       rasterizer.hpp
//     fragment stage: shade each covered pixel once              fragment_stage.hpp
//     framebuffer: toUnorm8, background, flip to top-row-first    framebuffer.hpp
//
// Every parallel step writes only its own chunk or tile, and tiles walk chunks in order,
// so the image is byte-identical for any thread count.
#include "scene/shadow_frustum.hpp"
#include "shading/faces.hpp"
#include "shading/light_block.hpp"
#include "soft/binner.hpp"
#include "soft/fragment_stage.hpp"
#include "soft/frame_stats.hpp"
#include "soft/primitive_assembly.hpp"
#include "soft/rasterizer.hpp"
#include "soft/rasterizer_msaa.hpp"
#include "soft/resolve.hpp"
#include "soft/shadow_map.hpp"
#include "soft/thread_pool.hpp"
#include "soft/vertex_stage.hpp"

#include <phong/error.hpp>
#include <phong/limits.hpp>
#include <phong/renderer.hpp>

#include <algorithm>
#include <chrono>
#include <immintrin.h>
#include <malloc.h>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace phong::soft {

namespace {

constexpr int kMaxSize = 16384;          // llvmpipe's largest render target
constexpr std::size_t kVertexChunk = 4096;
constexpr std::size_t kTriangleChunk = 8192;
constexpr std::size_t kMinVertexChunk = 512;
constexpr std::size_t kMinTriangleChunk = 512;

// Chunk size for `n` items: about 8 chunks per thread, within [lo, hi]. Which thread runs
// which chunk never changes the output, nor does the chunk size (tiles walk chunks in order).
std::size_t chunkSize(std::size_t n, std::size_t lo, std::size_t hi, int threads) {
    if (threads <= 1) return hi;
    return std::clamp(n / (std::size_t(threads) * 8) + 1, lo, hi);
}

void validate(const RenderOptions& o) {
    if (o.width < 1 || o.height < 1 || o.width > kMaxSize || o.height > kMaxSize)
        throw usageError("--size: width and height must be between 1 and " + std::to_string(kMaxSize) + " (got " +
                         std::to_string(o.width) + "x" + std::to_string(o.height) + ")");
    if (o.threads < 0) throw usageError("--threads: must be 0 (all cores) or more");
    checkFramebufferSize("--size", o.width, o.height);
    shadow::checkQualityOptions(o);
}

// The gl back end's uniform block holds kMaxLights; soft keeps the same limit so that a scene
// either renders on both back ends or fails on both.
void validate(const Scene& scene) {
    if (scene.objects.size() > 0xFFFF) throw backendError("soft: more than 65535 objects in one scene");
    checkTriangleCount(scene.objects);
    if (scene.lights.size() > std::size_t(shading::kMaxLights))
        throw backendError("soft: the scene has " + std::to_string(scene.lights.size()) +
                           " lights; one draw sums at most " + std::to_string(shading::kMaxLights));
}

int threadCount(const RenderOptions& o) {
    int n = o.threads > 0 ? o.threads : int(std::thread::hardware_concurrency());
    return std::clamp(n, 1, 256);
}

// The mesh as the vertex stage reads it: smooth normals when it has none; indices checked.
const Mesh& prepareMesh(const Object& object, std::vector<std::unique_ptr<Mesh>>& owned) {
    if (!object.mesh) throw backendError("soft: an object has no mesh");
    const Mesh& mesh = *object.mesh;
    if (mesh.indices.size() % 3 != 0) throw backendError("soft: mesh '" + mesh.name + "' has a partial triangle");
    // Indices are checked where they are read: by primitive assembly, in parallel — and here
    // first when smooth normals are to be computed from them.
    if (mesh.normals.size() == mesh.positions.size()) return mesh;
    for (std::uint32_t i : mesh.indices)
        if (i >= mesh.positions.size()) throw backendError("soft: mesh '" + mesh.name + "' has an index out of range");
    owned.push_back(std::make_unique<Mesh>(mesh));
    computeSmoothNormals(*owned.back());
    return *owned.back();
}

// Milliseconds since the last lap (or since it was made): RenderStats::stages.
class StageClock {
  public:
    double lap() {
        const auto now = std::chrono::steady_clock::now();
        const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
        last_ = now;
        return ms;
    }

  private:
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

struct ChunkJob {
    std::uint16_t object;
    std::size_t first, last;
};

// Per-thread scratch for the tile pass.
struct TileScratch {
    std::unique_ptr<TileBuffers> buffers = std::make_unique<TileBuffers>();
    std::vector<TileTriangle> triangles;
    FragmentStage fragments;
    bool fresh = true; // buffers never cleared yet; afterwards only covered rows need it
    std::uint64_t fragmentsShaded = 0; // this frame's fragments shaded by this thread (frame_stats.hpp)
    std::unique_ptr<MsaaTile> msaa; // issue 17: --msaa 4's sample buffers and pair lists, on first use
};

// Pass 1 of a tile. A dense mesh's triangle records are scattered over its chunks and long out
// of cache: each is fetched a few triangles ahead, which no hardware prefetcher can guess.
// Triangles from `first` on (their ids 1 + their index, as every triangle's).
void rasterizeTiles(std::span<const TileTriangle> triangles, std::size_t first, int tileX, int tileY,
                    TileBuffers& buffers, bool avx2, bool avx512) {
    constexpr std::size_t kAhead = 8;
    for (std::size_t i = first; i < triangles.size(); ++i) {
        if (i + kAhead < triangles.size()) {
            const char* next = reinterpret_cast<const char*>(triangles[i + kAhead].triangle);
            __builtin_prefetch(next), __builtin_prefetch(next + sizeof(SetupTriangle) - 1);
        }
        rasterizeTriangle(*triangles[i].triangle, std::uint32_t(i + 1), tileX, tileY, buffers, avx2, avx512);
    }
}

// [issue 17: MSAA] Pass 1 at every sample, then the single-sample shading of the pixels whose
// samples agree and the (quad, triangle) pairs and resolve of the rest (resolve.hpp).
void runMsaaTile(TileScratch& s, const FrameShading& frame, int tileX, int tileY, const Framebuffer& fb,
                 bool avx512) {
    if (!s.msaa) {
        s.msaa = std::make_unique<MsaaTile>();
        clearTile(s.msaa->samples);
    } else {
        clearCoveredRows(s.msaa->samples);
    }
    constexpr std::size_t kAhead = 8; // as rasterizeTiles fetches them
    for (std::size_t i = 0; i < s.triangles.size(); ++i) {
        if (i + kAhead < s.triangles.size()) {
            const char* next = reinterpret_cast<const char*>(s.triangles[i + kAhead].triangle);
            __builtin_prefetch(next), __builtin_prefetch(next + sizeof(SetupTriangle) - 1);
        }
        rasterizeTriangleMsaa(*s.triangles[i].triangle, std::uint32_t(i + 1), tileX, tileY, s.msaa->samples, avx512);
    }
    s.fragmentsShaded += s.msaa->shadeAndResolve(s.fragments, frame, s.triangles, tileX, tileY, fb);
}

// Each frame returns a new Image (8 MB at 1920×1080). glibc serves an allocation that size
// with a fresh mmap every time (its dynamic threshold rises only to the size last freed, and
// an equal request is mmapped again), so every frame page-faulted its whole image in — on a
// virtual machine that cost more than rendering it. A higher mmap threshold (and a trim
// threshold above it, since setting one turns the dynamic adjustment off) keeps such buffers
// in the heap, where the previous frame's freed image is reused. Process-wide, once; 32 MiB
// is the largest threshold glibc accepts (images up to 2896² stay in the heap).
void keepFrameBuffersInTheHeap() {
    static std::once_flag once;
    std::call_once(once, [] {
        mallopt(M_MMAP_THRESHOLD, 32 << 20);
        mallopt(M_TRIM_THRESHOLD, 64 << 20);
    });
}

class SoftRenderer final : public Renderer {
public:
    SoftRenderer() { keepFrameBuffersInTheHeap(); }
    using Renderer::render;
    void render(const Scene& scene, const RenderOptions& options, Image& target) override;
    std::string description() const override {
        return std::string("soft: ") + (avx512Available() ? "avx512, " : avx2Available() ? "avx2, " : "sse2, ") + std::to_string(threads_) + (threads_ == 1 ? " thread" : " threads");
    }

    RenderStats lastStats() const override { return stats_; }

private:
    void ensureThreads(int n);
    void runVertexStages(const Scene& scene, const RenderOptions& options, std::span<const Mesh* const> meshes);
    void runGeometry(const Scene& scene, const RenderOptions& options, std::span<const Mesh* const> meshes,
                     const TileGrid& grid, Image& image);
    void runTiles(const FrameShading& frame, std::span<const TriangleChunk> chunks, const TileGrid& grid,
                  const Framebuffer& fb, int samples);

    int threads_ = int(std::max(1u, std::thread::hardware_concurrency()));
    std::unique_ptr<ThreadPool> pool_;
    std::vector<TileScratch> scratch_;
    // Kept from frame to frame so that their memory is reused, not faulted in again.
    std::vector<VertexBuffer> vertices_;
    std::vector<TriangleChunk> chunks_;
    std::vector<std::uint32_t> tileCount_;
    RenderStats stats_;
    std::vector<ShadowMap> shadowMaps_; // per light, this frame's (shadow_map.hpp)
};

void SoftRenderer::ensureThreads(int n) {
    if (pool_ && pool_->size() == n) return;
    pool_.reset();
    pool_ = std::make_unique<ThreadPool>(n);
    scratch_.clear();
    scratch_.resize(std::size_t(n));
    threads_ = n;
}

void SoftRenderer::runVertexStages(const Scene& scene, const RenderOptions& options, std::span<const Mesh* const> meshes) {
    std::vector<VertexBuffer>& out = vertices_;
    out.resize(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        VertexUniforms u = vertexUniforms(scene.objects[i], scene, options);
        const Mesh& mesh = *meshes[i];
        out[i].stride = varyingStride(u);
        out[i].resize(mesh.positions.size());
        const std::size_t step = chunkSize(mesh.positions.size(), kMinVertexChunk, kVertexChunk, threads_);
        std::size_t chunks = (mesh.positions.size() + step - 1) / step;
        pool_->parallelFor(chunks, [&](std::size_t c, int) {
            runVertexStage(mesh, u, c * step, std::min(mesh.positions.size(), (c + 1) * step), out[i]);
        });
    }
}

// Job 0 sizes the frame's Image (allocating it, the first time, costs a page fault per 4 KiB:
// 2,000 at 1080p) while the other threads start on the triangle chunks.
void SoftRenderer::runGeometry(const Scene& scene, const RenderOptions& options, std::span<const Mesh* const> meshes,
                               const TileGrid& grid, Image& image) {
    const std::vector<VertexBuffer>& vertices = vertices_;
    std::vector<ChunkJob> jobs;
    std::size_t total = 0;
    for (const Mesh* m : meshes) total += m->triangleCount();
    // Enough chunks that every thread gets several (small meshes too), not so many that the
    // tile pass's walk over every chunk's bins costs more than it balances.
    const std::size_t step = chunkSize(total, kMinTriangleChunk, kTriangleChunk, threads_);
    for (std::size_t o = 0; o < meshes.size(); ++o)
        for (std::size_t t = 0; t < meshes[o]->triangleCount(); t += step)
            jobs.push_back({std::uint16_t(o), t, std::min(meshes[o]->triangleCount(), t + step)});
    chunks_.resize(jobs.size());
    pool_->parallelFor(jobs.size() + 1, [&](std::size_t j, int) {
        if (j == 0) {
            image.resize(options.width, options.height);
            return;
        }
        const ChunkJob& job = jobs[j - 1];
        AssemblyInput in{meshes[job.object], &vertices[job.object], job.object, options.width, options.height,
                         grid.tilesX, shading::cullFor(scene.objects[job.object].material, options), options.msaa};
        TriangleChunk& chunk = chunks_[j - 1];
        chunk.triangles.clear();
        chunk.tileOf.clear();
        chunk.clipped.resize(0);
        chunk.clipped.stride = vertices[job.object].stride;
        assembleTriangles(in, job.first, job.last, chunk);
        binChunk(grid, chunk);
    });
}

void SoftRenderer::runTiles(const FrameShading& frame, std::span<const TriangleChunk> chunks, const TileGrid& grid,
                            const Framebuffer& fb, int samples) {
    // Tiles go in row order: each thread starts on its own band of rows and steals from the
    // far end of another's (thread_pool.hpp), so two threads never write neighbouring tiles
    // but at the very end. (Handing out the busiest tiles first put two threads side by side
    // for the whole frame, each a third slower: docs/design-notes.md, thread scaling.)
    const std::size_t tiles = std::size_t(grid.count());
    tileCount_.assign(tiles, 0);
    for (const TriangleChunk& chunk : chunks)
        for (std::size_t t = 0; t < tiles; ++t) tileCount_[t] += chunk.binStart[t + 1] - chunk.binStart[t];
    const bool avx2 = avx2Available(), avx512 = avx512Available();
    pool_->parallelFor(tiles, [&](std::size_t tile, int thread) {
        TileScratch& s = scratch_[std::size_t(thread)];
        int tileX = int(tile % std::size_t(grid.tilesX)) * kTileSize, tileY = int(tile / std::size_t(grid.tilesX)) * kTileSize;
        s.triangles.clear();
        if (tileCount_[tile] == 0) // background only: the tile buffers stay clean
            return fillBackground(fb, tileX, tileY, kTileSize, kTileSize);
        s.triangles.reserve(tileCount_[tile]);
        for (const TriangleChunk& chunk : chunks) // chunks in submission order: draw order
            for (std::uint32_t k = chunk.binStart[tile]; k < chunk.binStart[tile + 1]; ++k)
                s.triangles.push_back({&chunk.triangles[chunk.binTriangles[k]], &chunk});
        if (samples > 1) return runMsaaTile(s, frame, tileX, tileY, fb, avx512);
        // A tile whose first triangle covers it (a full-frame plane's) is not cleared: that
        // triangle writes every row of it as clearing and drawing it would leave them.
        std::size_t first = 0;
        if (s.fresh)
            clearTile(*s.buffers);
        else if (avx512 && startTileWithCoveringTriangle(*s.triangles[0].triangle, 1, tileX, tileY, *s.buffers))
            first = 1;
        else
            clearCoveredRows(*s.buffers);
        s.fresh = false;
        rasterizeTiles(s.triangles, first, tileX, tileY, *s.buffers, avx2, avx512);
        s.fragmentsShaded += s.fragments.shadeTile(frame, s.triangles, *s.buffers, tileX, tileY, fb);
    });
}

// The floating-point mode of a frame, whatever the caller's: round to nearest, every exception
// masked (MXCSR's default), and denormal floats treated as zeros, as llvmpipe treats them while
// it draws (lp_rast.c, lp_draw_arrays.c: util_fpstate_set_denorms_to_zero, "the behavior
// required by D3D10"; GLSL ES 3.00 §4.5.1 lets any denormal be flushed to 0): results flushed to
// zero (FTZ) and denormal inputs read as zero (DAZ). A denormal costs this CPU a slow path per
// operation (a variant of the span shader whose products underflowed took 1.35–1.47× as long:
// design notes, "Session 12"), and the frame no longer depends on the caller's rounding mode.
// Set in the caller's thread for the frame and taken by the pool's workers
// (ThreadPool::parallelFor); the caller's own mode comes back on return.
class FrameFloatMode {
  public:
    FrameFloatMode() { _mm_setcsr(kMode); }
    ~FrameFloatMode() { _mm_setcsr(saved_); }
    FrameFloatMode(const FrameFloatMode&) = delete;
    FrameFloatMode& operator=(const FrameFloatMode&) = delete;

  private:
    static constexpr unsigned kMode = 0x1F80u | 0x8000u | 0x0040u; // default | FTZ | DAZ
    unsigned saved_ = _mm_getcsr();
};

void SoftRenderer::render(const Scene& scene, const RenderOptions& options, Image& image) {
    const FrameFloatMode floatMode;
    StageClock clock; // the vertex stage's time includes the checks and any normals made here
    validate(options);
    validate(scene);
    ensureThreads(threadCount(options));

    std::vector<std::unique_ptr<Mesh>> owned;
    std::vector<const Mesh*> meshes;
    for (const Object& object : scene.objects) meshes.push_back(&prepareMesh(object, owned));

    StageTimes stages;
    TileGrid grid = tileGrid(options.width, options.height);
    runVertexStages(scene, options, meshes);
    stages.vertexMs = clock.lap();
    runGeometry(scene, options, meshes, grid, image);
    stages.geometryMs = clock.lap();
    FrameShading frame = frameShading(scene, options, vertices_, meshes);
    if (shadow::anyCasts(scene, options) && (options.shading == Shading::Fragment || options.shading == Shading::Flat)) {
        shadowMaps_ = renderShadowMaps(scene, meshes, options, *pool_); // issue 17
        for (std::size_t i = 0; i < frame.lights.size(); ++i)
            if (shadowMaps_[i].size) frame.lights[i].shadow = &shadowMaps_[i];
    }
    stages.shadowMs = clock.lap();

    for (TileScratch& s : scratch_) s.fragmentsShaded = 0;
    runTiles(frame, chunks_, grid, makeFramebuffer(image, scene.background), options.msaa);
    stages.tileMs = clock.lap();
    stats_ = {};
    stats_.stages = stages;
    for (const Mesh* m : meshes) stats_.trianglesIn += m->triangleCount();
    countTriangles(chunks_, stats_);
    for (const TileScratch& s : scratch_) stats_.fragmentsShaded += s.fragmentsShaded;
}

} // namespace

} // namespace phong::soft

namespace phong {
std::unique_ptr<Renderer> makeSoftRenderer() { return std::make_unique<soft::SoftRenderer>(); }
} // namespace phong
