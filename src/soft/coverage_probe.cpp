// Coverage probe: each triangle on its own, through the same calls render() makes.
#include "soft/coverage_probe.hpp"

#include "soft/binner.hpp"
#include "soft/primitive_assembly.hpp"
#include "soft/rasterizer.hpp"
#include "soft/vertex_stage.hpp"

#include <memory>

namespace phong::soft {

namespace {

void accumulate(const TriangleChunk& chunk, const TileGrid& grid, CoverageGrid& out) {
    auto buffers = std::make_unique<TileBuffers>();
    for (const SetupTriangle& t : chunk.triangles) {
        for (int ty = t.minY >> kTileOrder; ty <= t.maxY >> kTileOrder; ++ty)
            for (int tx = t.minX >> kTileOrder; tx <= t.maxX >> kTileOrder; ++tx) {
                clearTile(*buffers);
                rasterizeTriangle(t, 1, tx * kTileSize, ty * kTileSize, *buffers);
                for (int ly = 0; ly < kTileSize; ++ly)
                    for (int lx = 0; lx < kTileSize; ++lx) {
                        int x = tx * kTileSize + lx, y = ty * kTileSize + ly;
                        if (buffers->id[ly * kTileSize + lx] && x < grid.width && y < grid.height)
                            ++out.count[std::size_t(y * grid.width + x)];
                    }
            }
    }
}

} // namespace

CoverageGrid coverageOfClip(const std::vector<glm::vec4>& clip, int width, int height, Cull cull) {
    Mesh mesh;
    VertexBuffer vb;
    vb.resize(clip.size());
    for (std::size_t i = 0; i < clip.size(); ++i) {
        mesh.indices.push_back(std::uint32_t(i));
        VertexPosition& p = vb.positions[i];
        p.clip = clip[i];
        p.clipMask = clipMask(clip[i]);
        p.window = p.clipMask ? glm::vec4(0.0f) : viewportTransform(clip[i], width, height);
    }
    TileGrid grid = tileGrid(width, height);
    CoverageGrid out{width, height, std::vector<int>(std::size_t(width) * std::size_t(height), 0)};
    TriangleChunk chunk;
    chunk.clipped.stride = vb.stride;
    assembleTriangles({&mesh, &vb, 0, width, height, grid.tilesX, cull}, 0, mesh.triangleCount(), chunk);
    accumulate(chunk, grid, out);
    return out;
}

CoverageGrid coverageOfWindow(const std::vector<glm::vec2>& window, int width, int height, Cull cull) {
    std::vector<glm::vec4> clip;
    for (glm::vec2 p : window)
        clip.emplace_back(p.x / (float(width) * 0.5f) - 1.0f, p.y / (float(height) * 0.5f) - 1.0f, 0.0f, 1.0f);
    return coverageOfClip(clip, width, height, cull);
}

} // namespace phong::soft
