// 4× multisampling on the soft back end: which samples an edge covers (llvmpipe's sample
// positions), and the resolve's arithmetic (u_blitter's msaa_resolve shader).
#include "soft/rasterizer_msaa.hpp"
#include "soft/resolve.hpp"
#include "soft/setup.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>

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
    for (TileBuffers& s : b->sample) clearTile(s);
    rasterizeTriangleMsaa(t, 1, 0, 0, *b, false);
    const std::size_t at = std::size_t(20 * kTileSize + 10); // pixel (10, 20): well inside in y
    EXPECT_EQ(b->sample[0].id[at], 1u);
    EXPECT_EQ(b->sample[1].id[at], 0u);
    EXPECT_EQ(b->sample[2].id[at], 1u);
    EXPECT_EQ(b->sample[3].id[at], 0u);
    EXPECT_EQ(b->sample[1].id[at - 1], 1u); // pixel 9: every sample inside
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
    for (TileBuffers& s : b->sample) clearTile(s);
    rasterizeTriangleMsaa(t, 1, 0, 0, *b, false);
    int covered = 0;
    for (const TileBuffers& s : b->sample)
        for (std::uint32_t id : s.id) covered += id == 1;
    EXPECT_GT(covered, 5);
}

} // namespace
} // namespace phong::soft
