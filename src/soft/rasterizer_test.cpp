// The rasterizer's two paths for small triangles — rows of 8 with AVX2, 4×4 blocks with SSE2
// — must write the same depth, ids and covered rows, bit for bit.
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

TEST(Rasterizer, SmallTrianglesRasterizeAlikeWithAvx2AndSse2) {
    if (!avx2Available()) GTEST_SKIP() << "this CPU has no AVX2: only the SSE2 path runs";
    std::mt19937 rng(5);
    for (float extent : {1.5f, 4.0f, 9.0f, 15.9f}) {
        const std::vector<SetupTriangle> tris = randomTriangles(rng, extent, 3000);
        int small = 0;
        for (const SetupTriangle& t : tris) small += t.small;
        ASSERT_GT(small, 1000) << "extent " << extent;
        for (int tile = 0; tile < 9; ++tile) {
            const int tileX = (tile % 3) * kTileSize, tileY = (tile / 3) * kTileSize;
            auto avx2 = std::make_unique<TileBuffers>(), sse2 = std::make_unique<TileBuffers>();
            clearTile(*avx2);
            clearTile(*sse2);
            for (std::size_t i = 0; i < tris.size(); ++i) {
                const SetupTriangle& t = tris[i];
                if (t.maxX < tileX || t.minX >= tileX + kTileSize || t.maxY < tileY || t.minY >= tileY + kTileSize)
                    continue;
                rasterizeTriangle(t, std::uint32_t(i + 1), tileX, tileY, *avx2);
                ForceSse2 force;
                rasterizeTriangle(t, std::uint32_t(i + 1), tileX, tileY, *sse2);
            }
            int drawn = 0;
            for (std::uint32_t id : avx2->id) drawn += id != 0;
            EXPECT_GT(drawn, 100) << "extent " << extent << " tile " << tile;
            EXPECT_EQ(std::memcmp(avx2->depth, sse2->depth, sizeof avx2->depth), 0)
                << "extent " << extent << " tile " << tile;
            EXPECT_EQ(std::memcmp(avx2->id, sse2->id, sizeof avx2->id), 0) << "extent " << extent << " tile " << tile;
            EXPECT_EQ(std::memcmp(avx2->rowCovered, sse2->rowCovered, sizeof avx2->rowCovered), 0) << "tile " << tile;
        }
    }
}

} // namespace
} // namespace phong::soft
