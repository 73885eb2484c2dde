// The rasterizer's paths for small triangles — rows of 16 with AVX-512, rows of 8 with AVX2,
// 4×4 blocks with SSE2 — must write the same depth, ids and covered rows, bit for bit.
#include "soft/fragment_stage.hpp"
#include "soft/rasterizer.hpp"
#include "soft/setup.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>

namespace phong::soft {
namespace {

struct ForceSse2 {
    ForceSse2() { forceSse2ForTesting(true); }
    ~ForceSse2() { forceSse2ForTesting(false); }
};

// Random triangles up to `extent` pixels across around random points of a 192×192 frame (a
// 3×3 grid of tiles), with random depths, drawn in order into every tile they touch.
std::vector<SetupTriangle> randomTriangles(std::mt19937& rng, float extent, int count) {
    std::uniform_real_distribution<float> centre(-8.0f, 200.0f), offset(-extent * 0.5f, extent * 0.5f),
        depth(0.0f, 1.0f);
    std::vector<SetupTriangle> out;
    while (int(out.size()) < count) {
        const float cx = centre(rng), cy = centre(rng);
        glm::vec4 w[3];
        for (glm::vec4& v : w) v = {cx + offset(rng), cy + offset(rng), depth(rng), 1.0f};
        SetupTriangle t;
        int order[3];
        if (setupTriangle(w, Cull::None, 192, 192, t, order)) out.push_back(t);
    }
    return out;
}

using Rasterize = void (*)(const SetupTriangle&, std::uint32_t, int, int, TileBuffers&);

// Draws random triangles of each size into the 9 tiles with `a` and with `b`: the depth, ids
// and covered rows must be equal byte for byte. `small`: more than a third of them must be
// small, else fewer than two thirds.
void expectAlike(Rasterize a, Rasterize b, std::initializer_list<float> extents = {1.5f, 4.0f, 9.0f, 15.9f},
                 bool small = true) {
    std::mt19937 rng(5);
    for (float extent : extents) {
        const std::vector<SetupTriangle> tris = randomTriangles(rng, extent, small ? 3000 : 300);
        int smallOnes = 0;
        for (const SetupTriangle& t : tris) smallOnes += t.small;
        if (small)
            ASSERT_GT(smallOnes, 1000) << "extent " << extent;
        else
            ASSERT_LT(smallOnes, 200) << "extent " << extent;
        for (int tile = 0; tile < 9; ++tile) {
            const int tileX = (tile % 3) * kTileSize, tileY = (tile / 3) * kTileSize;
            auto first = std::make_unique<TileBuffers>(), second = std::make_unique<TileBuffers>();
            clearTile(*first);
            clearTile(*second);
            for (std::size_t i = 0; i < tris.size(); ++i) {
                const SetupTriangle& t = tris[i];
                if (t.maxX < tileX || t.minX >= tileX + kTileSize || t.maxY < tileY || t.minY >= tileY + kTileSize)
                    continue;
                a(t, std::uint32_t(i + 1), tileX, tileY, *first);
                b(t, std::uint32_t(i + 1), tileX, tileY, *second);
            }
            int drawn = 0;
            for (std::uint32_t id : first->id) drawn += id != 0;
            EXPECT_GT(drawn, 100) << "extent " << extent << " tile " << tile;
            EXPECT_EQ(std::memcmp(first->depth, second->depth, sizeof first->depth), 0)
                << "extent " << extent << " tile " << tile;
            EXPECT_EQ(std::memcmp(first->id, second->id, sizeof first->id), 0)
                << "extent " << extent << " tile " << tile;
            EXPECT_EQ(std::memcmp(first->rowCovered, second->rowCovered, sizeof first->rowCovered), 0)
                << "tile " << tile;
        }
    }
}

TEST(Rasterizer, SmallTrianglesRasterizeAlikeWithAvx2AndSse2) {
    if (!avx2Available()) GTEST_SKIP() << "this CPU has no AVX2: only the SSE2 path runs";
    expectAlike(
        [](const SetupTriangle& t, std::uint32_t id, int x, int y, TileBuffers& b) {
            rasterizeTriangle(t, id, x, y, b); // AVX2
        },
        [](const SetupTriangle& t, std::uint32_t id, int x, int y, TileBuffers& b) {
            ForceSse2 force;
            rasterizeTriangle(t, id, x, y, b);
        });
}

// rasterizeTriangle with AVX-512 off (AVX2 rows, SSE2 blocks) and on.
void withoutAvx512(const SetupTriangle& t, std::uint32_t id, int x, int y, TileBuffers& b) {
    rasterizeTriangle(t, id, x, y, b, true, false);
}
void withAvx512(const SetupTriangle& t, std::uint32_t id, int x, int y, TileBuffers& b) {
    rasterizeTriangle(t, id, x, y, b, true, true);
}

TEST(Rasterizer, SmallTrianglesRasterizeAlikeWithAvx512AndAvx2) {
    if (!avx512Available()) GTEST_SKIP() << "this CPU has no AVX-512";
    expectAlike(withoutAvx512, withAvx512);
}

// Larger triangles: AVX-512 rows through the partially covered 16×16 blocks against the SSE2
// 4×4 blocks.
TEST(Rasterizer, PartialBlocksRasterizeAlikeWithAvx512AndSse2Blocks) {
    if (!avx512Available()) GTEST_SKIP() << "this CPU has no AVX-512";
    expectAlike(withoutAvx512, withAvx512, {40.0f, 80.0f, 150.0f}, false);
}

} // namespace
} // namespace phong::soft
