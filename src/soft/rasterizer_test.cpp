// The rasterizer's paths for small triangles — rows of 16 with AVX-512, rows of 8 with AVX2,
// 4×4 blocks with SSE2 — must write the same depth, ids and covered rows, bit for bit.
#include "soft/fragment_stage.hpp"
#include "soft/rasterizer.hpp"
#include "soft/setup.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

// The rasterizer's depth of pixel (x, y) of a triangle (rasterizer.cpp: depthTest4x4).
std::uint32_t pixelDepth(const SetupTriangle& t, int x, int y) {
    const float zx = t.z.a0 + t.z.dadx * float(x);
    return depthUnorm24(zx + t.z.dady * float(y));
}

// Hierarchical z (TileBuffers::blockMax): a region said hidden behind `most` has no pixel whose
// depth is below it, for planes flat and steep, near 0, 1 and beyond, at small and large
// coordinates, and bounds just above, at and below the region's least depth; and the bound is
// tight enough to hide most regions whose least depth is a few units above it.
TEST(Rasterizer, HiddenRegionsHoldNoPixelThatPassesTheDepthTest) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), slope(-1.0f, 1.0f);
    int hidden = 0, tight = 0, tightHidden = 0;
    for (int k = 0; k < 20000; ++k) {
        SetupTriangle t;
        const float steep = k % 4 == 0 ? 1e-2f : k % 4 == 1 ? 1e-4f : k % 4 == 2 ? 1e-6f : 0.0f;
        t.z.dadx = steep * slope(rng), t.z.dady = steep * slope(rng);
        const int size = k % 3 == 0 ? 64 : 16;
        const int x = size * int(unit(rng) * (k % 2 ? 8.0f : 256.0f)),
                  y = size * int(unit(rng) * (k % 2 ? 8.0f : 256.0f));
        t.z.a0 = unit(rng) * 1.2f - 0.1f - t.z.dadx * float(x) - t.z.dady * float(y);
        std::uint32_t least = 0xFFFFFFFFu;
        for (int py = y; py < y + size; ++py)
            for (int px = x; px < x + size; ++px) least = std::min(least, pixelDepth(t, px, py));
        const int offsets[] = {-3, -1, 0, 1, 2};
        const std::uint32_t most = std::uint32_t(std::max<std::int64_t>(0, std::int64_t(least) + offsets[k % 5]));
        const bool isHidden = regionHidden(t, x, y, size, most);
        if (isHidden) {
            ++hidden;
            ASSERT_GE(least, most) << "plane " << t.z.a0 << " " << t.z.dadx << " " << t.z.dady << " at " << x << ","
                                   << y << " size " << size;
        }
        if (steep <= 1e-6f && k % 2 && least >= 8 && least < 16777215) {
            ++tight;
            tightHidden += regionHidden(t, x, y, size, least - 8);
        }
    }
    EXPECT_GT(hidden, 1000);
    EXPECT_GT(tightHidden, tight * 9 / 10) << tightHidden << " of " << tight;
}

// Triangles over whole tiles in random depth order, flat and tilted, some drawn twice or one
// unit apart (where a bound off by one would show): the depth and ids after drawing them in
// order, with the hidden blocks skipped, are those of each triangle's own pixels merged by
// GL_LESS, one triangle at a time into buffers no other triangle touched.
TEST(Rasterizer, HiddenBlocksAreSkippedWithoutChangingDepthOrIds) {
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<SetupTriangle> tris;
    for (int layer = 0; layer < 40; ++layer) {
        float z[3];
        const float base = unit(rng);
        for (float& v : z) v = layer % 3 == 0 ? base : base + 0.05f * (unit(rng) - 0.5f);
        if (layer % 7 == 6) { // the previous layer again, and one unit nearer
            tris.push_back(tris.back());
            tris.push_back(tris.back());
            tris.back().z.a0 -= 1.0f / 16777215.0f;
            continue;
        }
        const glm::vec4 w[3] = {{0.0f, 0.0f, z[0], 1.0f}, {420.0f, 0.0f, z[1], 1.0f}, {0.0f, 420.0f, z[2], 1.0f}};
        SetupTriangle t;
        int order[3];
        ASSERT_TRUE(setupTriangle(w, Cull::None, 192, 192, t, order));
        tris.push_back(t);
    }
    for (bool avx512 : {false, true}) {
        if (avx512 && !avx512Available()) continue;
        for (int tile = 0; tile < 9; ++tile) {
            const int tileX = (tile % 3) * kTileSize, tileY = (tile / 3) * kTileSize;
            auto drawn = std::make_unique<TileBuffers>(), merged = std::make_unique<TileBuffers>(),
                 alone = std::make_unique<TileBuffers>();
            clearTile(*drawn);
            clearTile(*merged);
            for (std::size_t i = 0; i < tris.size(); ++i) {
                const std::uint32_t id = std::uint32_t(i + 1);
                rasterizeTriangle(tris[i], id, tileX, tileY, *drawn, true, avx512);
                clearTile(*alone);
                rasterizeTriangle(tris[i], id, tileX, tileY, *alone, true, avx512);
                for (int p = 0; p < kTileSize * kTileSize; ++p)
                    if (alone->id[p] && alone->depth[p] < merged->depth[p])
                        merged->depth[p] = alone->depth[p], merged->id[p] = id;
            }
            EXPECT_EQ(std::memcmp(drawn->depth, merged->depth, sizeof drawn->depth), 0) << "tile " << tile;
            EXPECT_EQ(std::memcmp(drawn->id, merged->id, sizeof drawn->id), 0) << "tile " << tile;
        }
    }
}

// A tile's first triangle that covers it, written without a clear (startTileWithCoveringTriangle),
// leaves the buffers — depth, ids, covered rows and block bounds — exactly as clearing the
// last frame's rows and drawing it do, also where its depth reaches 1 and beyond (those pixels
// fail against the clear depth) or below 0; and a first triangle that leaves a pixel of the
// tile uncovered is refused with the buffers untouched.
TEST(Rasterizer, CoveringFirstTriangleLeavesTheTileAsClearingAndDrawingIt) {
    if (!avx512Available()) GTEST_SKIP() << "this CPU has no AVX-512: tiles are always cleared";
    std::mt19937 rng(29);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), tilt(-0.004f, 0.004f);
    const std::vector<SetupTriangle> before = randomTriangles(rng, 40.0f, 400); // last frame's, in some tiles
    int covering = 0, refused = 0;
    for (int trial = 0; trial < 60; ++trial) {
        // A large triangle over the 192×192 frame (or, every fourth, one that leaves a corner
        // of some tile out), a depth plane from below 0 to beyond 1, then a few more.
        const float near = 1.3f * unit(rng) - 0.15f;
        const float reach = trial % 4 == 3 ? 150.0f : 500.0f;
        const float dx = tilt(rng), dy = tilt(rng);
        auto depthAt = [&](float x, float y) { return near + dx * x + dy * y; };
        const glm::vec4 w[3] = {{-4.0f, -4.0f, depthAt(0, 0), 1.0f},
                                {reach, -4.0f, depthAt(reach, 0), 1.0f},
                                {-4.0f, reach, depthAt(0, reach), 1.0f}};
        std::vector<SetupTriangle> tris(1);
        int order[3];
        ASSERT_TRUE(setupTriangle(w, Cull::None, 192, 192, tris[0], order));
        const std::vector<SetupTriangle> more = randomTriangles(rng, 60.0f, 30);
        tris.insert(tris.end(), more.begin(), more.end());
        for (int tile = 0; tile < 9; ++tile) {
            const int tileX = (tile % 3) * kTileSize, tileY = (tile / 3) * kTileSize;
            // As the binner hands them out: only triangles whose bounds reach into the tile.
            auto inTile = [&](const SetupTriangle& t) {
                return t.maxX >= tileX && t.minX < tileX + kTileSize && t.maxY >= tileY && t.minY < tileY + kTileSize;
            };
            auto cleared = std::make_unique<TileBuffers>(), started = std::make_unique<TileBuffers>();
            clearTile(*cleared);
            if (trial % 2 == 0) // else a tile that nothing covered last frame
                for (std::size_t i = 0; i < before.size(); ++i)
                    if (inTile(before[i]))
                        rasterizeTriangle(before[i], std::uint32_t(i + 1), tileX, tileY, *cleared, true, true);
            std::memcpy(started.get(), cleared.get(), sizeof(TileBuffers));
            clearCoveredRows(*cleared);
            std::size_t first = 0;
            if (startTileWithCoveringTriangle(tris[0], 1, tileX, tileY, *started)) {
                first = 1, ++covering;
            } else {
                ++refused;
                clearCoveredRows(*started);
            }
            if (first == 0) { // refused: untouched, so clearing it gives the same
                ASSERT_EQ(std::memcmp(started.get(), cleared.get(), sizeof(TileBuffers)), 0) << "tile " << tile;
            }
            for (std::size_t i = 0; i < tris.size(); ++i) {
                if (!inTile(tris[i])) continue;
                rasterizeTriangle(tris[i], std::uint32_t(i + 1), tileX, tileY, *cleared, true, true);
                if (i >= first) rasterizeTriangle(tris[i], std::uint32_t(i + 1), tileX, tileY, *started, true, true);
            }
            ASSERT_EQ(std::memcmp(cleared.get(), started.get(), sizeof(TileBuffers)), 0)
                << "trial " << trial << " tile " << tile << (first ? " (covering)" : " (refused)");
        }
    }
    EXPECT_GT(covering, 300);
    EXPECT_GT(refused, 30);
}

} // namespace
} // namespace phong::soft
