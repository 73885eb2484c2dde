// The soft back end: the chapter's pipeline on the CPU, one visible call per stage.
//
//   vertex stage      (per object, parallel over vertices)        vertex_stage.hpp
//   primitive assembly, clipping, setup, binning (parallel over chunks of triangles)
//                                                                 primitive_assembly.hpp, clipper.hpp, setup.hpp, binner.hpp
//   per tile (parallel over tiles):
//     rasterizer: depth test + triangle ids, in draw order       rasterizer.hpp
//     fragment stage: shade each covered pixel once              fragment_stage.hpp
//     framebuffer: clear, toUnorm8, flip to top-row-first        framebuffer.hpp
//
// Every parallel step writes only its own chunk or tile, and tiles walk chunks in order,
// so the image is byte-identical for any thread count.
#include "soft/binner.hpp"
#include "soft/fragment_stage.hpp"
#include "soft/primitive_assembly.hpp"
#include "soft/rasterizer.hpp"
#include "soft/thread_pool.hpp"
#include "soft/vertex_stage.hpp"

#include "shading/light_block.hpp"

#include <phong/error.hpp>
#include <phong/limits.hpp>
#include <phong/renderer.hpp>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace phong::soft {

namespace {

constexpr int kMaxSize = 16384;          // llvmpipe's largest render target
constexpr std::size_t kVertexChunk = 4096;
constexpr std::size_t kTriangleChunk = 8192;

void validate(const RenderOptions& o) {
    if (o.width < 1 || o.height < 1 || o.width > kMaxSize || o.height > kMaxSize)
        throw usageError("--size: width and height must be between 1 and " + std::to_string(kMaxSize) + " (got " +
                         std::to_string(o.width) + "x" + std::to_string(o.height) + ")");
    if (o.threads < 0) throw usageError("--threads: must be 0 (all cores) or more");
    checkFramebufferSize("--size", o.width, o.height);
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
    for (std::uint32_t i : mesh.indices)
        if (i >= mesh.positions.size()) throw backendError("soft: mesh '" + mesh.name + "' has an index out of range");
    if (mesh.normals.size() == mesh.positions.size()) return mesh;
    owned.push_back(std::make_unique<Mesh>(mesh));
    computeSmoothNormals(*owned.back());
    return *owned.back();
}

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
};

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
    Image render(const Scene& scene, const RenderOptions& options) override;
    std::string description() const override {
        return std::string("soft: ") + (avx2Available() ? "avx2, " : "sse2, ") + std::to_string(threads_) + (threads_ == 1 ? " thread" : " threads");
    }

private:
    void ensureThreads(int n);
    void runVertexStages(const Scene& scene, const RenderOptions& options, std::span<const Mesh* const> meshes);
    void runGeometry(const RenderOptions& options, std::span<const Mesh* const> meshes, const TileGrid& grid,
                     Image& image);
    void runTiles(const FrameShading& frame, std::span<const TriangleChunk> chunks, const TileGrid& grid,
                  const Framebuffer& fb);

    int threads_ = int(std::max(1u, std::thread::hardware_concurrency()));
    std::unique_ptr<ThreadPool> pool_;
    std::vector<TileScratch> scratch_;
    // Kept from frame to frame so that their memory is reused, not faulted in again.
    std::vector<VertexBuffer> vertices_;
    std::vector<TriangleChunk> chunks_;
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
        out[i].stride = varyingStride(options.shading, options.twoSided);
        out[i].resize(mesh.positions.size());
        std::size_t chunks = (mesh.positions.size() + kVertexChunk - 1) / kVertexChunk;
        pool_->parallelFor(chunks, [&](std::size_t c, int) {
            runVertexStage(mesh, u, c * kVertexChunk, std::min(mesh.positions.size(), (c + 1) * kVertexChunk), out[i]);
        });
    }
}

// Job 0 allocates the frame's Image (std::vector zero-fills its 8 MB at 1080p on one thread)
// while the other threads start on the triangle chunks.
void SoftRenderer::runGeometry(const RenderOptions& options, std::span<const Mesh* const> meshes, const TileGrid& grid,
                               Image& image) {
    const std::vector<VertexBuffer>& vertices = vertices_;
    std::vector<ChunkJob> jobs;
    for (std::size_t o = 0; o < meshes.size(); ++o)
        for (std::size_t t = 0; t < meshes[o]->triangleCount(); t += kTriangleChunk)
            jobs.push_back({std::uint16_t(o), t, std::min(meshes[o]->triangleCount(), t + kTriangleChunk)});
    chunks_.resize(jobs.size());
    pool_->parallelFor(jobs.size() + 1, [&](std::size_t j, int) {
        if (j == 0) {
            image = Image(options.width, options.height);
            return;
        }
        const ChunkJob& job = jobs[j - 1];
        AssemblyInput in{meshes[job.object], &vertices[job.object], job.object, options.width, options.height, options.cull};
        TriangleChunk& chunk = chunks_[j - 1];
        chunk.triangles.clear();
        chunk.clipped.resize(0);
        chunk.clipped.stride = vertices[job.object].stride;
        assembleTriangles(in, job.first, job.last, chunk);
        binChunk(grid, chunk);
    });
}

void SoftRenderer::runTiles(const FrameShading& frame, std::span<const TriangleChunk> chunks, const TileGrid& grid,
                            const Framebuffer& fb) {
    pool_->parallelFor(std::size_t(grid.count()), [&](std::size_t tile, int thread) {
        TileScratch& s = scratch_[std::size_t(thread)];
        int tileX = int(tile % std::size_t(grid.tilesX)) * kTileSize, tileY = int(tile / std::size_t(grid.tilesX)) * kTileSize;
        clearTileColour(fb, tileX, tileY, kTileSize);
        s.triangles.clear();
        for (const TriangleChunk& chunk : chunks) // chunks in submission order: draw order
            for (std::uint32_t k = chunk.binStart[tile]; k < chunk.binStart[tile + 1]; ++k)
                s.triangles.push_back({&chunk.triangles[chunk.binTriangles[k]], &chunk});
        if (s.triangles.empty()) return; // background only: the tile buffers stay clean
        if (s.fresh) clearTile(*s.buffers);
        else clearCoveredRows(*s.buffers);
        s.fresh = false;
        for (std::size_t i = 0; i < s.triangles.size(); ++i)
            rasterizeTriangle(*s.triangles[i].triangle, std::uint32_t(i + 1), tileX, tileY, *s.buffers);
        s.fragments.shadeTile(frame, s.triangles, *s.buffers, tileX, tileY, fb);
    });
}

Image SoftRenderer::render(const Scene& scene, const RenderOptions& options) {
    validate(options);
    validate(scene);
    ensureThreads(threadCount(options));

    std::vector<std::unique_ptr<Mesh>> owned;
    std::vector<const Mesh*> meshes;
    for (const Object& object : scene.objects) meshes.push_back(&prepareMesh(object, owned));

    static const bool TIMES = getenv("PHONG_SOFT_TIMES") != nullptr; // TEMP
    auto T0 = std::chrono::steady_clock::now();
    TileGrid grid = tileGrid(options.width, options.height);
    runVertexStages(scene, options, meshes);
    auto T1 = std::chrono::steady_clock::now();
    Image image;
    runGeometry(options, meshes, grid, image);
    auto T2 = std::chrono::steady_clock::now();
    FrameShading frame = frameShading(scene, options, vertices_, meshes);
    auto T3 = std::chrono::steady_clock::now();

    runTiles(frame, chunks_, grid, makeFramebuffer(image, scene.background));
    auto T4 = std::chrono::steady_clock::now();
    if (TIMES) {
        auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
        std::size_t tris = 0; for (auto& c : chunks_) tris += c.triangles.size();
        fprintf(stderr, "TIMES vtx %.2f geom %.2f fs %.2f tiles %.2f total %.2f chunks %zu tris %zu\n", ms(T0,T1), ms(T1,T2), ms(T2,T3), ms(T3,T4), ms(T0,T4), chunks_.size(), tris);
    }
    return image;
}

} // namespace

} // namespace phong::soft

namespace phong {
std::unique_ptr<Renderer> makeSoftRenderer() { return std::make_unique<soft::SoftRenderer>(); }
} // namespace phong
