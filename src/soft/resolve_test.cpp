// 4× multisampling on the soft back end: which samples an edge covers (llvmpipe's sample
// positions), and the resolve's arithmetic (u_blitter's msaa_resolve shader).
#include "soft/rasterizer_msaa.hpp"
#include "soft/resolve.hpp"
#include "soft/framebuffer.hpp"
#include "soft/setup.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

namespace phong::soft {
namespace {

// A pixel whose 4 samples hold one colour resolves to it: the layer-0 shortcut is exact.
TEST(Resolve, FourEqualSamplesResolveToThemselves) {
    for (int v = 0; v < 256; ++v) {
        const std::uint8_t s[4] = {std::uint8_t(v), std::uint8_t(v), std::uint8_t(v), std::uint8_t(v)};
        EXPECT_EQ(resolveSamples(s), v);
    }
}

// The average rounds to nearest even, in float: (0 + 0 + 0 + 2)/4 = 0.5 → 0, (1+1+1+2)/4 = 1.25 → 1,
// (255 + 255 + 0 + 0)/4 = 127.5 → 128, and three parts of 255 with one of 26 → 197.75 → 198.
TEST(Resolve, AveragesLikeTheBlitShader) {
    const std::uint8_t a[4] = {0, 0, 0, 2}, b[4] = {1, 1, 1, 2}, c[4] = {255, 255, 0, 0}, d[4] = {255, 255, 255, 26};
    EXPECT_EQ(resolveSamples(a), 0);
    EXPECT_EQ(resolveSamples(b), 1);
    EXPECT_EQ(resolveSamples(c), 128);
    EXPECT_EQ(resolveSamples(d), 198);
}

// The 4-channel, 4-pixel resolve is the per-channel one, lane by lane, for every kind of mix.
TEST(Resolve, FourPixelsAtOnceMatchOneChannelAtATime) {
    std::mt19937 rng(4);
    for (int n = 0; n < 5000; ++n) {
        alignas(16) std::uint8_t rgba[kMsaaSamples][4][4]; // sample, pixel, channel
        for (auto& sample : rgba)
            for (auto& pixel : sample)
                for (std::uint8_t& c : pixel)
                    c = std::uint8_t(n < 64 ? (n * 37 + (&c - &rgba[0][0][0]) * 11) & 0xFF : rng());
        __m128i bySample[kMsaaSamples];
        for (int s = 0; s < kMsaaSamples; ++s) bySample[s] = _mm_load_si128(reinterpret_cast<const __m128i*>(rgba[s]));
        alignas(16) std::uint8_t got[4][4];
        _mm_store_si128(reinterpret_cast<__m128i*>(got), resolveQuad(bySample));
        for (int p = 0; p < 4; ++p)
            for (int c = 0; c < 4; ++c) {
                const std::uint8_t v[kMsaaSamples] = {rgba[0][p][c], rgba[1][p][c], rgba[2][p][c], rgba[3][p][c]};
                ASSERT_EQ(got[p][c], resolveSamples(v)) << "pixel " << p << ", channel " << c << " of case " << n;
            }
    }
}

// A triangle whose right edge is the vertical line x = 10.5 (GL window coordinates) covers the
// samples of pixel 10 left of its centre — 0 (x + 0.375) and 2 (x + 0.125) — and not 1, 3.
TEST(RasterizerMsaa, AnEdgeThroughThePixelCentreCoversTheSamplesLeftOfIt) {
    const glm::vec4 w[3] = {{2.0f, 2.0f, 0.5f, 1.0f}, {10.5f, 2.0f, 0.5f, 1.0f}, {10.5f, 30.0f, 0.5f, 1.0f}};
    SetupTriangle t;
    int order[3];
    ASSERT_TRUE(setupTriangleMsaa(w, Cull::None, 64, 64, t, order));
    auto b = std::make_unique<MsaaTileBuffers>();
    clearTile(*b);
    rasterizeTriangleMsaa(t, 1, 0, 0, *b, false);
    // Pixel (10, 20): well inside in y.
    EXPECT_EQ(b->id[MsaaTileBuffers::at(10, 20, 0)], 1u);
    EXPECT_EQ(b->id[MsaaTileBuffers::at(10, 20, 1)], 0u);
    EXPECT_EQ(b->id[MsaaTileBuffers::at(10, 20, 2)], 1u);
    EXPECT_EQ(b->id[MsaaTileBuffers::at(10, 20, 3)], 0u);
    EXPECT_EQ(b->id[MsaaTileBuffers::at(9, 20, 1)], 1u); // pixel 9: every sample inside
}

// A sliver 0.3 px wide between two pixel centres covers no centre (setupTriangle drops it)
// but does cover samples: 4× keeps it.
TEST(RasterizerMsaa, ThinTrianglesBetweenPixelCentresKeepTheirSamples) {
    const glm::vec4 w[3] = {{10.55f, 2.0f, 0.5f, 1.0f}, {10.85f, 2.0f, 0.5f, 1.0f}, {10.85f, 40.0f, 0.5f, 1.0f}};
    SetupTriangle t;
    int order[3];
    EXPECT_FALSE(setupTriangle(w, Cull::None, 64, 64, t, order));
    ASSERT_TRUE(setupTriangleMsaa(w, Cull::None, 64, 64, t, order));
    auto b = std::make_unique<MsaaTileBuffers>();
    clearTile(*b);
    rasterizeTriangleMsaa(t, 1, 0, 0, *b, false);
    int covered = 0;
    for (std::uint32_t id : b->id) covered += id == 1;
    EXPECT_GT(covered, 5);
}

// Sample buffers as a 4× tile leaves them: whole quads of one triangle, pixels of two or three
// (edges), background, row pairs no rasterizer marked — at random, with `seed`.
std::unique_ptr<MsaaTileBuffers> randomSamples(unsigned seed) {
    std::mt19937 rng(seed);
    auto b = std::make_unique<MsaaTileBuffers>();
    clearTile(*b);
    for (int pair = 0; pair < kTileSize / 2; ++pair) {
        if (rng() % 5 == 0) continue; // nothing here
        b->rowCovered[pair] = 1;
        for (int qx = 0; qx < kTileSize; qx += 2) {
            const unsigned kind = rng() % 4; // 0, 1: one triangle; 2: an edge; 3: background
            const std::uint32_t id = kind == 3 ? 0 : 1 + rng() % 40;
            for (int p = 0; p < 4; ++p)
                for (int s = 0; s < kMsaaSamples; ++s) {
                    const bool other = kind == 2 && rng() % 3 == 0;
                    b->id[MsaaTileBuffers::at(qx + (p & 1), 2 * pair + (p >> 1), s)] =
                        other ? std::uint32_t(rng() % 41) : id;
                }
        }
    }
    return b;
}

// mergeSamples keeps a quad whose pixels' samples agree as its ids, and gives a quad some pixel
// of which has samples that differ to the pairs (mixed), with AVX-512 as without.
TEST(MergeSamples, QuadsWhoseSamplesAgreeGoToTheSingleSamplePassTheRestAreMixed) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const auto b = randomSamples(seed);
        const int h = seed % 3 == 0 ? 37 : kTileSize; // an odd image's last tile, too
        for (bool avx512 : {false, true}) {
            if (avx512 && !avx512Available()) continue;
            forceAvx2ForTesting(!avx512);
            auto merged = std::make_unique<TileBuffers>();
            clearTile(*merged);
            std::uint64_t mixed[kTileSize / 2];
            mergeSamples(*b, h, *merged, mixed);
            forceAvx2ForTesting(false);
            for (int pair = 0; pair < kTileSize / 2; ++pair) {
                const bool read = 2 * pair < h && b->rowCovered[pair];
                bool any = false;
                for (int qx = 0; qx < kTileSize; qx += 2) {
                    bool agree = true;
                    for (int p = 0; p < 4; ++p) {
                        const int lx = qx + (p & 1), ly = 2 * pair + (p >> 1);
                        for (int s = 1; s < kMsaaSamples; ++s)
                            agree = agree && b->id[MsaaTileBuffers::at(lx, ly, s)] == b->id[MsaaTileBuffers::at(lx, ly, 0)];
                    }
                    ASSERT_EQ((mixed[pair] >> qx & 3) == 3, read && !agree) << "seed " << seed << " pair " << pair;
                    ASSERT_EQ(mixed[pair] >> qx & 3, (mixed[pair] >> qx & 1) ? 3u : 0u);
                    if (!read) continue;
                    for (int p = 0; p < 4; ++p) {
                        const std::size_t at = std::size_t((2 * pair + (p >> 1)) * kTileSize + qx + (p & 1));
                        ASSERT_EQ(merged->id[at], agree ? b->id[MsaaTileBuffers::at(qx + (p & 1), 2 * pair + (p >> 1), 0)] : 0u)
                            << "seed " << seed;
                        any = any || merged->id[at] != 0;
                    }
                    any = any || !agree;
                }
                EXPECT_EQ(merged->rowCovered[pair] != 0, read && any) << "seed " << seed << " pair " << pair;
            }
        }
    }
}

// The mixed quads' pairs (distinct triangles by first appearance, the pixels each holds) and
// their resolve into the image are the same with AVX-512 as with SSE2.
TEST(MergeSamples, MixedQuadsListAndResolveTheSameWithAvx512) {
    if (!avx512Available()) GTEST_SKIP() << "no AVX-512 on this CPU";
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const auto b = randomSamples(seed);
        auto merged = std::make_unique<TileBuffers>();
        std::uint64_t mixed[kTileSize / 2];
        mergeSamples(*b, kTileSize, *merged, mixed);
        std::vector<MixedQuad> quads[2];
        std::vector<FragmentStage::MsaaQuad> pairs[2];
        Image image[2];
        std::mt19937 rng(seed);
        std::vector<std::uint32_t> colours;
        for (int k = 0; k < 2; ++k) {
            forceAvx2ForTesting(k == 0);
            listMixedQuads(*b, mixed, 64, 128, quads[k], pairs[k]);
            if (colours.empty())
                for (std::size_t j = 0; j < 4 * pairs[k].size(); ++j) colours.push_back(std::uint32_t(rng()));
            image[k].resize(64 + 61, 128 + 63); // the last column and row of an odd image cut quads
            resolveMixedQuads(*b, quads[k], pairs[k], colours.data(), 64, 128,
                              makeFramebuffer(image[k], {0.2f, 0.4f, 0.6f, 1.0f}));
        }
        forceAvx2ForTesting(false);
        ASSERT_GT(pairs[0].size(), quads[0].size()) << "some quads hold several triangles";
        ASSERT_EQ(quads[0].size(), quads[1].size());
        for (std::size_t q = 0; q < quads[0].size(); ++q) {
            ASSERT_EQ(quads[0][q].lx, quads[1][q].lx);
            ASSERT_EQ(quads[0][q].ly, quads[1][q].ly);
            ASSERT_EQ(quads[0][q].count, quads[1][q].count);
            ASSERT_EQ(quads[0][q].first, quads[1][q].first);
        }
        ASSERT_EQ(pairs[0].size(), pairs[1].size());
        for (std::size_t j = 0; j < pairs[0].size(); ++j) {
            ASSERT_EQ(pairs[0][j].id, pairs[1][j].id) << "seed " << seed << " pair " << j;
            ASSERT_EQ(pairs[0][j].lanes, pairs[1][j].lanes) << "seed " << seed << " pair " << j;
            ASSERT_EQ(pairs[0][j].x, pairs[1][j].x);
            ASSERT_EQ(pairs[0][j].y, pairs[1][j].y);
        }
        EXPECT_EQ(image[0].pixels, image[1].pixels) << "seed " << seed;
    }
}

} // namespace
} // namespace phong::soft
