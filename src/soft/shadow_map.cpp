// The depth pass of each casting light (see shadow_map.hpp). Like the main frame it is byte-
// identical for any thread count: chunks are assembled in parallel but binned and walked in
// submission order, and each tile writes only its own texels.
#include "soft/shadow_map.hpp"

#include "scene/assets.hpp"
#include "scene/shadow_frustum.hpp"
#include "soft/binner.hpp"
#include "soft/fragment_stage.hpp" // avx2Available
#include "soft/primitive_assembly.hpp"
#include "soft/rasterizer.hpp"
#include "soft/vertex_stage.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace phong::soft {

float polygonOffset(const glm::vec4& v0, const glm::vec4& v1, const glm::vec4& v2, float factor, float units) {
    const glm::vec3 d01 = glm::vec3(v0) - glm::vec3(v1), d20 = glm::vec3(v2) - glm::vec3(v0);
    const float ooa = 1.0f / (d01.x * d20.y - d01.y * d20.x);
    const float res1 = d20.z * d01.y - d20.y * d01.z, res2 = d20.x * d01.z - d20.z * d01.x;
    const float dzdx = std::abs(res1 * ooa), dzdy = std::abs(res2 * ooa);
    const float slope = dzdx > dzdy ? dzdx : dzdy;
    return float(double(units) * (1.0 / 16777215.0) * 2.0) + slope * factor;
}

namespace {

constexpr std::size_t kChunk = 8192;

const VertexPosition& positionOf(const VertexBuffer& vertices, const TriangleChunk& chunk, std::uint32_t ref) {
    return (ref & kClipped) ? chunk.clipped.positions[ref & ~kClipped] : vertices.positions[ref];
}

// The light's view of every object: vertex stage, assembly, offset depth planes, bins.
struct DepthGeometry {
    std::vector<VertexBuffer> vertices;
    std::vector<TriangleChunk> chunks;
};

void runDepthGeometry(const Scene& scene, std::span<const Mesh* const> meshes, const shadow::LightCamera& cam, int size,
                      ThreadPool& pool, DepthGeometry& g) {
    g.vertices.resize(meshes.size());
    struct Job {
        std::size_t object, first, last;
    };
    std::vector<Job> jobs;
    for (std::size_t o = 0; o < meshes.size(); ++o) {
        VertexUniforms u;
        u.worldMat = scene.objects[o].world;
        u.viewMat = cam.view;
        u.projMat = cam.proj;
        u.width = u.height = size;
        u.shading = Shading::None;
        g.vertices[o].stride = varyingStride(Shading::None, false);
        g.vertices[o].resize(meshes[o]->positions.size());
        const std::size_t n = meshes[o]->positions.size(), step = 4096;
        pool.parallelFor((n + step - 1) / step, [&](std::size_t c, int) {
            runVertexStage(*meshes[o], u, c * step, std::min(n, (c + 1) * step), g.vertices[o]);
        });
        for (std::size_t t = 0; t < meshes[o]->triangleCount(); t += kChunk)
            jobs.push_back({o, t, std::min(meshes[o]->triangleCount(), t + kChunk)});
    }
    const TileGrid grid = tileGrid(size, size);
    g.chunks.resize(jobs.size());
    pool.parallelFor(jobs.size(), [&](std::size_t j, int) {
        const Job& job = jobs[j];
        const VertexBuffer& vb = g.vertices[job.object];
        AssemblyInput in{meshes[job.object], &vb, std::uint16_t(job.object), size, size, grid.tilesX, Cull::None};
        TriangleChunk& chunk = g.chunks[j];
        chunk.triangles.clear();
        chunk.tileOf.clear();
        chunk.clipped.resize(0);
        chunk.clipped.stride = vb.stride;
        assembleTriangles(in, job.first, job.last, chunk);
        for (SetupTriangle& t : chunk.triangles) {
            const glm::vec4& w0 = positionOf(vb, chunk, t.vertex[0]).window;
            const glm::vec4& w1 = positionOf(vb, chunk, t.vertex[1]).window;
            const glm::vec4& w2 = positionOf(vb, chunk, t.vertex[2]).window;
            t.z.a0 += polygonOffset(w0, w1, w2, shadow::kOffsetFactor, shadow::kOffsetUnits);
        }
        binChunk(grid, chunk);
    });
}

void rasterizeDepth(const DepthGeometry& g, int size, ThreadPool& pool, ShadowMap& map) {
    const TileGrid grid = tileGrid(size, size);
    std::vector<std::unique_ptr<TileBuffers>> buffers(std::size_t(pool.size()));
    for (auto& b : buffers) b = std::make_unique<TileBuffers>();
    const bool avx2 = avx2Available();
    pool.parallelFor(std::size_t(grid.count()), [&](std::size_t tile, int thread) {
        TileBuffers& b = *buffers[std::size_t(thread)];
        clearTile(b);
        const int tileX = int(tile % std::size_t(grid.tilesX)) * kTileSize;
        const int tileY = int(tile / std::size_t(grid.tilesX)) * kTileSize;
        std::uint32_t id = 1;
        for (const TriangleChunk& chunk : g.chunks) // in submission order: draw order
            for (std::uint32_t k = chunk.binStart[tile]; k < chunk.binStart[tile + 1]; ++k)
                rasterizeTriangle(chunk.triangles[chunk.binTriangles[k]], id++, tileX, tileY, b, avx2);
        const int w = std::min(kTileSize, size - tileX), h = std::min(kTileSize, size - tileY);
        for (int ly = 0; ly < h; ++ly)
            std::copy_n(&b.depth[std::size_t(ly * kTileSize)], w,
                        &map.depth[std::size_t(tileY + ly) * std::size_t(size) + std::size_t(tileX)]);
    });
}

} // namespace

std::vector<ShadowMap> renderShadowMaps(const Scene& scene, std::span<const Mesh* const> meshes,
                                        const RenderOptions& options, ThreadPool& pool) {
    std::vector<ShadowMap> maps(scene.lights.size());
    if (scene.objects.empty()) return maps;
    const Bounds box = bounds(scene.objects);
    DepthGeometry geometry;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        if (!shadow::casts(scene.lights[i], options)) continue;
        const shadow::LightCamera cam = shadow::lightCamera(scene.lights[i], box);
        ShadowMap& map = maps[i];
        map.size = options.shadowSize;
        map.shadowMat = cam.shadowMat;
        map.depth.assign(std::size_t(map.size) * std::size_t(map.size), 0);
        runDepthGeometry(scene, meshes, cam, map.size, pool, geometry);
        rasterizeDepth(geometry, map.size, pool, map);
    }
    return maps;
}

} // namespace phong::soft
