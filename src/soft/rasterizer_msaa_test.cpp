// The 4-samples-at-once MSAA rasterizers (rasterizer_msaa_avx2.cpp, _avx512.cpp) against the single-sample
// rasterizer run at each sample (atSample): the same depth and ids, bit for bit, in every
// sample's buffer, for random small triangles drawn over each other into one tile.
#include "soft/fragment_stage.hpp" // avx2Available
#include "soft/rasterizer_msaa.hpp"
#include "soft/setup.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>

namespace phong::soft {
namespace {

using OnePass = void (*)(const SetupTriangle&, std::uint32_t, int, int, MsaaTileBuffers&);

void expectSameAsPerSample(OnePass onePass) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> at(-4.0f, 68.0f), size(-16.0f, 16.0f), depth(-0.1f, 1.1f);
    auto fast = std::make_unique<MsaaTileBuffers>(), slow = std::make_unique<MsaaTileBuffers>();
    for (int s = 0; s < kMsaaSamples; ++s) clearTile(fast->sample[s]), clearTile(slow->sample[s]);
    int drawn = 0, large = 0;
    for (std::uint32_t id = 1; drawn < 3000; ++id) {
        const float x = at(rng), y = at(rng);
        const glm::vec4 w[3] = {{x, y, depth(rng), 1.0f},
                                {x + size(rng), y + size(rng), depth(rng), 1.0f},
                                {x + size(rng), y + size(rng), depth(rng), 1.0f}};
        SetupTriangle t;
        int order[3];
        if (!setupTriangleMsaa(w, Cull::None, 64, 64, t, order) || !onePassFits(t)) continue;
        large += !t.small;
        ++drawn;
        onePass(t, id, 0, 0, *fast);
        for (int s = 0; s < kMsaaSamples; ++s) rasterizeTriangle(atSample(t, s), id, 0, 0, slow->sample[s], false);
    }
    EXPECT_GT(large, 300) << "triangles over 15 px too";
    for (int s = 0; s < kMsaaSamples; ++s) {
        const TileBuffers &f = fast->sample[s], &w = slow->sample[s];
        int covered = 0;
        for (int i = 0; i < kTileSize * kTileSize; ++i) {
            ASSERT_EQ(f.id[i], w.id[i]) << "sample " << s << " pixel " << i;
            ASSERT_EQ(f.depth[i], w.depth[i]) << "sample " << s << " pixel " << i;
            covered += f.id[i] != 0;
        }
        EXPECT_GT(covered, kTileSize * kTileSize / 2) << "the triangles cover most of the tile";
        for (int pair = 0; pair < kTileSize / 2; ++pair) EXPECT_EQ(f.rowCovered[pair], w.rowCovered[pair]);
    }
}

TEST(RasterizerMsaa, FourSamplesAtOnceMatchTheSingleSampleRasterizerPerSample) {
    if (!avx2Available()) GTEST_SKIP() << "no AVX2 on this CPU";
    expectSameAsPerSample(rasterizeSmallTriangleMsaaAvx2);
}

TEST(RasterizerMsaa, TwoRowsPerVectorMatchTheSingleSampleRasterizerPerSample) {
    if (!avx512Available()) GTEST_SKIP() << "no AVX-512 on this CPU";
    expectSameAsPerSample(rasterizeSmallTriangleMsaaAvx512);
}

} // namespace
} // namespace phong::soft
