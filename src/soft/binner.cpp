// Binner: a counting sort of (tile, triangle) pairs — count, prefix-sum, fill — which keeps
// each tile's triangles in the order they were submitted.
#include "soft/binner.hpp"

namespace phong::soft {

namespace {

template <typename Visit>
void forEachTile(const SetupTriangle& t, Visit visit, int tilesX) {
    int tx0 = t.minX >> kTileOrder, tx1 = t.maxX >> kTileOrder;
    int ty0 = t.minY >> kTileOrder, ty1 = t.maxY >> kTileOrder;
    for (int ty = ty0; ty <= ty1; ++ty)
        for (int tx = tx0; tx <= tx1; ++tx) visit(std::size_t(ty * tilesX + tx));
}

} // namespace

TileGrid tileGrid(int width, int height) {
    return {width, height, (width + kTileSize - 1) / kTileSize, (height + kTileSize - 1) / kTileSize};
}

void binChunk(const TileGrid& grid, TriangleChunk& chunk) {
    std::vector<std::uint32_t>& start = chunk.binStart;
    start.assign(std::size_t(grid.count()) + 1, 0);
    // Most triangles of a dense mesh lie in one tile, which setup noted in tileOf: only the
    // others' records are read again here.
    const std::size_t n = chunk.triangles.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (chunk.tileOf[i] != kManyTiles) ++start[chunk.tileOf[i] + 1];
        else forEachTile(chunk.triangles[i], [&](std::size_t tile) { ++start[tile + 1]; }, grid.tilesX);
    }
    for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    chunk.binTriangles.resize(start.back());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t i = 0; i < n; ++i) {
        if (chunk.tileOf[i] != kManyTiles) chunk.binTriangles[fill[chunk.tileOf[i]]++] = i;
        else forEachTile(chunk.triangles[i], [&](std::size_t tile) { chunk.binTriangles[fill[tile]++] = i; }, grid.tilesX);
    }
}

} // namespace phong::soft
