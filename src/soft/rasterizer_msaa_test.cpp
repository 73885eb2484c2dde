// The 4× rasterizer (rasterizer_msaa.cpp: SSE2, rasterizer_msaa_avx512.cpp: AVX-512) against the
// single-sample rasterizer run at each sample (atSample): the same depth and ids, bit for bit,
// at every sample, and the same covered row pairs, for random triangles small and large drawn
// over each other into a tile of a larger framebuffer (so that triangles cross its borders).
#include "soft/fragment_stage.hpp" // avx512Available
#include "soft/rasterizer_msaa.hpp"
#include "soft/setup.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>

namespace phong::soft {
namespace {

void expectSameAsPerSample(bool avx512) {
    constexpr int kTileX = 64, kTileY = 128; // the tile in a 192 × 256 framebuffer
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> at(-4.0f, 68.0f), depth(-0.1f, 1.1f);
    std::uniform_real_distribution<float> small(-16.0f, 16.0f), large(-90.0f, 90.0f);
    auto fast = std::make_unique<MsaaTileBuffers>();
    auto slow = std::make_unique<TileBuffers[]>(kMsaaSamples);
    clearTile(*fast);
    for (int s = 0; s < kMsaaSamples; ++s) clearTile(slow[s]);
    int drawn = 0, onePass = 0;
    for (std::uint32_t id = 1; drawn < 3000; ++id) {
        std::uniform_real_distribution<float>& size = id % 4 == 0 ? large : small;
        const float x = kTileX + at(rng), y = kTileY + at(rng);
        const glm::vec4 w[3] = {{x, y, depth(rng), 1.0f},
                                {x + size(rng), y + size(rng), depth(rng), 1.0f},
                                {x + size(rng), y + size(rng), depth(rng), 1.0f}};
        SetupTriangle t;
        int order[3];
        if (!setupTriangleMsaa(w, Cull::None, 192, 256, t, order)) continue;
        onePass += onePassFits(t);
        ++drawn;
        rasterizeTriangleMsaa(t, id, kTileX, kTileY, *fast, avx512);
        for (int s = 0; s < kMsaaSamples; ++s) rasterizeTriangle(atSample(t, s), id, kTileX, kTileY, slow[s], false);
    }
    EXPECT_GT(onePass, 1000) << "small triangles";
    EXPECT_GT(drawn - onePass, 300) << "large triangles, by 16×16 blocks";
    int covered = 0;
    for (int ly = 0; ly < kTileSize; ++ly)
        for (int lx = 0; lx < kTileSize; ++lx)
            for (int s = 0; s < kMsaaSamples; ++s) {
                const std::size_t i = MsaaTileBuffers::at(lx, ly, s), j = std::size_t(ly * kTileSize + lx);
                ASSERT_EQ(fast->id[i], slow[s].id[j]) << "sample " << s << " of pixel " << lx << ", " << ly;
                ASSERT_EQ(fast->depth[i], slow[s].depth[j]) << "sample " << s << " of pixel " << lx << ", " << ly;
                covered += fast->id[i] != 0;
            }
    EXPECT_GT(covered, kTileSize * kTileSize * kMsaaSamples / 2) << "the triangles cover most of the tile";
    for (int pair = 0; pair < kTileSize / 2; ++pair) {
        bool any = false;
        for (int s = 0; s < kMsaaSamples; ++s) any = any || slow[s].rowCovered[pair];
        EXPECT_EQ(fast->rowCovered[pair] != 0, any) << "row pair " << pair;
    }
    clearCoveredRows(*fast);
    auto cleared = std::make_unique<MsaaTileBuffers>();
    clearTile(*cleared);
    EXPECT_EQ(std::memcmp(fast.get(), cleared.get(), sizeof(MsaaTileBuffers)), 0) << "clearCoveredRows clears all";
}

TEST(RasterizerMsaa, QuadsWithSse2MatchTheSingleSampleRasterizerPerSample) { expectSameAsPerSample(false); }

TEST(RasterizerMsaa, QuadsWithAvx512MatchTheSingleSampleRasterizerPerSample) {
    if (!avx512Available()) GTEST_SKIP() << "no AVX-512 on this CPU";
    expectSameAsPerSample(true);
}

} // namespace
} // namespace phong::soft
