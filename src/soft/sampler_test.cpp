// Tests for the sampler: hand-computed llvmpipe results for bilinear, wrap, nearest, LOD and
// mip blending, plus SIMD-vs-scalar agreement on random inputs and NaN/Inf robustness.
#include "soft/sampler.hpp"

#include "soft/fragment_stage.hpp" // avx2Available

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace phong::soft {
namespace {

using Rgba = std::array<int, 4>;

const float kInv255 = static_cast<float>(1.0 / 255.0);

Image solid(int w, int h, Rgba c) {
    Image img(w, h);
    for (int i = 0; i < w * h; ++i)
        for (int k = 0; k < 4; ++k) img.pixels[std::size_t(i) * 4 + std::size_t(k)] = std::uint8_t(c[std::size_t(k)]);
    return img;
}

// A full mip chain of random texels from w × h down to 1 × 1.
std::vector<Image> randomChain(int w, int h, std::mt19937& rng) {
    std::vector<Image> levels;
    for (int s = w, t = h;; s = std::max(s / 2, 1), t = std::max(t / 2, 1)) {
        Image img(s, t);
        for (auto& b : img.pixels) b = std::uint8_t(rng());
        levels.push_back(img);
        if (s == 1 && t == 1) return levels;
    }
}

Image row(std::initializer_list<Rgba> texels) {
    Image img(int(texels.size()), 1);
    int x = 0;
    for (const Rgba& c : texels) {
        for (int k = 0; k < 4; ++k) img.at(x, 0)[k] = std::uint8_t(c[std::size_t(k)]);
        ++x;
    }
    return img;
}

Texture texture(std::vector<Image> levels, Wrap wrap, Filter filter) {
    Texture t;
    t.levels = std::move(levels);
    t.wrap = wrap;
    t.filter = filter;
    return t;
}

// A full chain of solid levels: level k has colour (10 + 30k, 200 − 20k, 5k, 255).
Texture solidChain(int size) {
    std::vector<Image> levels;
    for (int k = 0, s = size; s >= 1; ++k, s /= 2)
        levels.push_back(solid(s, s, {10 + 30 * k, 200 - 20 * k, 5 * k, 255}));
    return texture(std::move(levels), Wrap::Repeat, Filter::Trilinear);
}

QuadCoords same(float s, float t) { return {{s, s, s, s}, {t, t, t, t}}; }

// A quad at (s0, t0) whose coordinates step (dsdx, dtdx) per pixel in x and (dsdy, dtdy) in y.
QuadCoords stepped(float s0, float t0, float dsdx, float dtdx, float dsdy, float dtdy) {
    return {{s0, s0 + dsdx, s0 + dsdy, s0 + dsdx + dsdy}, {t0, t0 + dtdx, t0 + dtdy, t0 + dtdx + dtdy}};
}

// The pixel's colour must be exactly the unorm8 value c, converted as llvmpipe converts it.
::testing::AssertionResult isRgba8(const QuadColours& q, int p, Rgba c) {
    const float got[4] = {q.r[p], q.g[p], q.b[p], q.a[p]};
    for (int k = 0; k < 4; ++k)
        if (got[k] != float(c[std::size_t(k)]) * kInv255)
            return ::testing::AssertionFailure() << "pixel " << p << " channel " << k << ": got " << got[k] * 255.0f
                                                 << "/255, want " << c[std::size_t(k)];
    return ::testing::AssertionSuccess();
}

bool bitEqual(const QuadColours& a, const QuadColours& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(SamplerTest, LerpIsLlvmpipesRoundedForm) {
    EXPECT_EQ(detail::lerp8(0, 255, 128), 128);  // (32640 + 128) >> 8
    EXPECT_EQ(detail::lerp8(100, 0, 128), 50);   // 100 + floor(−49.5)
    EXPECT_EQ(detail::lerp8(0, 255, 64), 64);    // 64.25 → 64
    EXPECT_EQ(detail::lerp8(200, 100, 64), 175); // 200 + floor(−24.5)
    EXPECT_EQ(detail::lerp8(7, 7, 255), 7);
    EXPECT_EQ(detail::lerp8(0, 255, 255), 254); // weights never reach 256
}

// sampler_avx512.cpp's lerp16 in pmulhrsw form, (d·(w·128) + 2^14) >> 15 with d = b − a, as
// the instruction computes it per 16-bit lane, for every 8-bit a, b and weight.
TEST(SamplerTest, PmulhrswLerpEqualsTheRoundedFormForEveryInput) {
    int wrong = 0;
    for (int a = 0; a < 256; ++a)
        for (int b = 0; b < 256; ++b)
            for (int w = 0; w < 256; ++w) {
                const std::int32_t product = std::int32_t(std::int16_t(b - a)) * std::int32_t(std::int16_t(w << 7));
                const int viaMulhrs = a + std::int16_t((product + 0x4000) >> 15);
                if (viaMulhrs != detail::lerp8(a, b, w)) ++wrong;
            }
    EXPECT_EQ(wrong, 0);
}

TEST(SamplerTest, MagnificationBlendsTwoTexelsWithEightBitWeights) {
    // 2×1 level 0 plus a 1×1 level 1 in a colour that must not appear (magnification = level 0).
    Texture tex = texture({row({{0, 100, 200, 255}, {255, 0, 100, 255}}), solid(1, 1, {7, 7, 7, 7})}, Wrap::ClampToEdge,
                          Filter::Trilinear);
    // Pixel 0 at s = 0.5 (texel space 0.5: weight 128), pixel 1 at s = 0.375 (0.25: weight 64).
    const QuadCoords q{{0.5f, 0.375f, 0.5f, 0.375f}, {0.5f, 0.5f, 0.5f, 0.5f}};
    EXPECT_LT(quadLod(tex, q), 0.0f);
    const QuadColours c = sampleQuad(tex, q);
    EXPECT_TRUE(isRgba8(c, 0, {128, 50, 150, 255}));
    EXPECT_TRUE(isRgba8(c, 1, {64, 75, 175, 255}));
    EXPECT_TRUE(isRgba8(c, 2, {128, 50, 150, 255}));
    EXPECT_TRUE(isRgba8(c, 3, {64, 75, 175, 255}));
}

TEST(SamplerTest, RepeatWrapsNegativeAndBeyondOne) {
    for (Image base : {row({{10, 0, 0, 255}, {20, 0, 0, 255}, {40, 0, 0, 255}, {80, 0, 0, 255}}),
                       row({{10, 0, 0, 255}, {20, 0, 0, 255}, {40, 0, 0, 255}})}) { // pot and npot paths
        const Texture tex = texture({base}, Wrap::Repeat, Filter::Bilinear);
        const QuadColours wrapped = sampleQuad(tex, {{-0.25f, 1.25f, -0.75f, 2.0f}, {0.5f, 0.5f, 0.5f, 0.5f}});
        const QuadColours inside = sampleQuad(tex, {{0.75f, 0.25f, 0.25f, 0.0f}, {0.5f, 0.5f, 0.5f, 0.5f}});
        EXPECT_TRUE(bitEqual(wrapped, inside)) << "width " << base.width;
    }
    const Texture tex4 = texture({row({{10, 0, 0, 255}, {20, 0, 0, 255}, {40, 0, 0, 255}, {80, 0, 0, 255}})},
                                 Wrap::Repeat, Filter::Bilinear);
    const QuadColours c = sampleQuad(tex4, {{0.75f, 0.0f, 0.25f, 1.0f}, {0.5f, 0.5f, 0.5f, 0.5f}});
    EXPECT_TRUE(isRgba8(c, 0, {60, 0, 0, 255})); // texels 2, 3 at weight 128: 40 + (40·128 + 128) >> 8
    EXPECT_TRUE(isRgba8(c, 1, {45, 0, 0, 255})); // s = 0 blends the last texel with the first
    EXPECT_TRUE(isRgba8(c, 2, {15, 0, 0, 255}));
    EXPECT_TRUE(isRgba8(c, 3, {45, 0, 0, 255}));
}

TEST(SamplerTest, ClampToEdgeHoldsTheEdgeTexels) {
    const Texture tex = texture({row({{10, 1, 0, 255}, {20, 2, 0, 255}, {40, 3, 0, 255}, {80, 4, 0, 255}})},
                                Wrap::ClampToEdge, Filter::Bilinear);
    const QuadColours c = sampleQuad(tex, {{0.0f, 1.0f, -5.0f, 7.0f}, {0.5f, -3.0f, 9.0f, 0.5f}});
    EXPECT_TRUE(isRgba8(c, 0, {10, 1, 0, 255}));
    EXPECT_TRUE(isRgba8(c, 1, {80, 4, 0, 255}));
    EXPECT_TRUE(isRgba8(c, 2, {10, 1, 0, 255}));
    EXPECT_TRUE(isRgba8(c, 3, {80, 4, 0, 255}));
}

TEST(SamplerTest, NearestPicksFloorOfTexelCoordinate) {
    const Image four = row({{10, 0, 0, 255}, {20, 0, 0, 255}, {40, 0, 0, 255}, {80, 0, 0, 255}});
    const Image three = row({{10, 0, 0, 255}, {20, 0, 0, 255}, {40, 0, 0, 255}});
    const QuadColours r4 = sampleQuad(texture({four}, Wrap::Repeat, Filter::Nearest), {{0.49f, 0.5f, -0.1f, 1.0f}, {}});
    EXPECT_TRUE(isRgba8(r4, 0, {20, 0, 0, 255}));
    EXPECT_TRUE(isRgba8(r4, 1, {40, 0, 0, 255}));
    EXPECT_TRUE(isRgba8(r4, 2, {80, 0, 0, 255})); // floor(−0.4) = −1 → texel 3
    EXPECT_TRUE(isRgba8(r4, 3, {10, 0, 0, 255})); // s = 1 wraps to texel 0
    const QuadColours r3 =
        sampleQuad(texture({three}, Wrap::Repeat, Filter::Nearest), {{-0.1f, 0.999f, 0.34f, 0.0f}, {}});
    EXPECT_TRUE(isRgba8(r3, 0, {40, 0, 0, 255})); // fract 0.9 · 3 = 2.7
    EXPECT_TRUE(isRgba8(r3, 1, {40, 0, 0, 255}));
    EXPECT_TRUE(isRgba8(r3, 2, {20, 0, 0, 255}));
    EXPECT_TRUE(isRgba8(r3, 3, {10, 0, 0, 255}));
    const QuadColours c4 =
        sampleQuad(texture({four}, Wrap::ClampToEdge, Filter::Nearest), {{1.0f, -0.2f, 0.0f, 0.74f}, {}});
    EXPECT_TRUE(isRgba8(c4, 0, {80, 0, 0, 255}));
    EXPECT_TRUE(isRgba8(c4, 1, {10, 0, 0, 255}));
    EXPECT_TRUE(isRgba8(c4, 2, {10, 0, 0, 255}));
    EXPECT_TRUE(isRgba8(c4, 3, {40, 0, 0, 255}));
}

TEST(SamplerTest, LodFollowsTexelsPerPixel) {
    const Texture tex = solidChain(64); // 7 levels
    const float texel = 1.0f / 64.0f;
    EXPECT_EQ(quadLod(tex, stepped(0.28125f, 0.5f, texel, 0, 0, texel)), 0.0f);
    EXPECT_EQ(quadLod(tex, stepped(0.28125f, 0.5f, 2 * texel, 0, 0, 2 * texel)), 1.0f);
    EXPECT_EQ(quadLod(tex, stepped(0.28125f, 0.5f, 4 * texel, 0, 0, 4 * texel)), 2.0f);
    EXPECT_TRUE(isRgba8(sampleQuad(tex, stepped(0.28125f, 0.5f, texel, 0, 0, texel)), 3, {10, 200, 0, 255}));
    EXPECT_TRUE(isRgba8(sampleQuad(tex, stepped(0.28125f, 0.5f, 2 * texel, 0, 0, 2 * texel)), 3, {40, 180, 5, 255}));
    EXPECT_TRUE(isRgba8(sampleQuad(tex, stepped(0.28125f, 0.5f, 4 * texel, 0, 0, 4 * texel)), 3, {70, 160, 10, 255}));
    // Far beyond the chain: the last level (1×1, level 6), with no blend.
    EXPECT_TRUE(isRgba8(sampleQuad(tex, stepped(0.0f, 0.0f, 1000.0f, 0, 0, 0)), 0, {190, 80, 30, 255}));
}

TEST(SamplerTest, LodOneSamplesEqualLevelOneBilinear) {
    std::mt19937 rng(7);
    std::vector<Image> levels;
    for (int s = 32; s >= 1; s /= 2) {
        Image img(s, s);
        for (auto& b : img.pixels) b = std::uint8_t(rng());
        levels.push_back(img);
    }
    const Texture tri = texture(levels, Wrap::Repeat, Filter::Trilinear);
    const Texture level1 = texture({levels[1]}, Wrap::Repeat, Filter::Bilinear);
    const float step = 2.0f / 32.0f;
    for (float s0 : {0.0f, 0.40625f, 0.8125f, -1.5f})
        for (float t0 : {0.0f, 0.21875f, 0.96875f}) {
            const QuadCoords q = stepped(s0, t0, step, 0, 0, step);
            ASSERT_EQ(quadLod(tri, q), 1.0f);
            EXPECT_TRUE(bitEqual(sampleQuad(tri, q), sampleQuad(level1, q))) << s0 << ", " << t0;
        }
}

TEST(SamplerTest, AnisotropicLodUsesTheLongerAxisOfSquares) {
    const Texture tex = solidChain(64);
    const float texel = 1.0f / 64.0f;
    // 4 texels per pixel in x, 1 in y: rho² = max(16, 1) → lod 2.
    EXPECT_EQ(quadLod(tex, stepped(0.5f, 0.5f, 4 * texel, 0, 0, texel)), 2.0f);
    EXPECT_EQ(quadLod(tex, stepped(0.5f, 0.5f, texel, 0, 0, -4 * texel)), 2.0f);
    // Diagonal x step (2, 2) texels: exact rho² = 4 + 4 = 8 → lod 1.5 (rho_approx would say 1).
    EXPECT_EQ(quadLod(tex, stepped(0.5f, 0.5f, 2 * texel, 2 * texel, 0, 0)), 1.5f);
    // rho² = 5: fast_log2(5) = (2 − 1) + 1.25 → lod 1.125, not log2(5)/2 ≈ 1.161.
    EXPECT_EQ(quadLod(tex, stepped(0.5f, 0.5f, 2 * texel, texel, 0, 0)), 1.125f);
    // Non-square texture: derivatives are scaled by each axis' own size.
    const Texture wide = texture({solid(128, 32, {0, 0, 0, 255})}, Wrap::Repeat, Filter::Trilinear);
    EXPECT_EQ(quadLod(wide, stepped(0.5f, 0.5f, 1.0f / 128, 0, 0, 8.0f / 32)), 3.0f);
    // Constant coordinates: rho = 0 → exponent field 0 → lod = 0.5·(−128 + 1) = −63.5.
    EXPECT_EQ(quadLod(tex, same(0.5f, 0.5f)), -63.5f);
}

TEST(SamplerTest, MipBlendPairsAndTruncatedWeight) {
    auto expectBlend = [](float lod, int n, int l0, int l1, int w) {
        const MipBlend m = mipBlend(lod, n);
        EXPECT_EQ(m.level0, l0) << lod;
        EXPECT_EQ(m.level1, l1) << lod;
        EXPECT_EQ(m.weight, w) << lod;
    };
    expectBlend(1.5f, 7, 1, 2, 128);
    expectBlend(0.25f, 7, 0, 1, 64);
    expectBlend(1.999f, 7, 1, 2, 255); // trunc(0.999·256) = 255
    expectBlend(2.0f, 7, 2, 3, 0);
    expectBlend(-0.5f, 7, 0, 0, 0);
    expectBlend(5.5f, 7, 5, 6, 128);
    expectBlend(6.5f, 7, 6, 6, 0);
    expectBlend(0.5f, 1, 0, 0, 0);
    expectBlend(std::numeric_limits<float>::quiet_NaN(), 7, 0, 0, 0);
}

TEST(SamplerTest, MipBlendAtLodOneAndAHalfIsTheRoundedMidpoint) {
    std::vector<Image> levels = {solid(4, 4, {0, 0, 0, 0}), solid(2, 2, {40, 255, 0, 9}),
                                 solid(1, 1, {200, 0, 255, 9})};
    const Texture tex = texture(levels, Wrap::Repeat, Filter::Trilinear);
    const QuadCoords q = stepped(0.125f, 0.125f, 0.5f, 0.5f, 0, 0); // (2, 2) texels → lod 1.5
    ASSERT_EQ(quadLod(tex, q), 1.5f);
    // 40 + (160·128 + 128) >> 8 = 120; 255 + (−255·128 + 128) >> 8 = 128; 0 → 128; 9 stays 9.
    const QuadColours c = sampleQuad(tex, q);
    for (int p = 0; p < 4; ++p) EXPECT_TRUE(isRgba8(c, p, {120, 128, 128, 9}));
}

TEST(SamplerTest, NonFiniteCoordinatesAreDeterministicAndInRange) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float bad[] = {nan, inf, -inf, 1e30f, -1e30f, 3e9f, -2.2e9f};
    std::mt19937 rng(3);
    for (int w : {64, 37}) {
        std::vector<Image> levels;
        for (int s = w, t = 23; s >= 1 || t >= 1; s /= 2, t /= 2) {
            Image img(std::max(s, 1), std::max(t, 1));
            for (auto& b : img.pixels) b = std::uint8_t(rng());
            levels.push_back(img);
            if (s <= 1 && t <= 1) break;
        }
        for (Wrap wrap : {Wrap::Repeat, Wrap::ClampToEdge})
            for (Filter filter : {Filter::Trilinear, Filter::Bilinear, Filter::Nearest}) {
                const Texture tex = texture(levels, wrap, filter);
                for (float x : bad) {
                    for (const QuadCoords& q :
                         {same(x, 0.5f), same(0.5f, x), QuadCoords{{0.1f, x, 0.2f, 0.3f}, {x, 0, 0, x}}}) {
                        const QuadColours a = sampleQuad(tex, q), b = detail::sampleQuadScalar(tex, q);
                        EXPECT_TRUE(bitEqual(a, b)) << x;
                        if (avx2Available()) {
                            EXPECT_TRUE(bitEqual(detail::sampleQuadAvx2(tex, q), b)) << x;
                        }
                        EXPECT_TRUE(bitEqual(a, sampleQuad(tex, q)));
                        for (int p = 0; p < 4; ++p) EXPECT_TRUE(a.r[p] >= 0.0f && a.r[p] <= 1.0f);
                    }
                }
            }
    }
}

// The SSE2 path (sampleQuad) and, on CPUs that have it, the AVX2 path both equal the scalar one.
TEST(SamplerTest, SimdPathMatchesScalarPathBitForBit) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> coord(-3.0f, 3.0f);
    std::uniform_real_distribution<float> logScale(-12.0f, 4.0f);
    for (auto [w, h] : {std::pair{64, 32}, std::pair{37, 23}, std::pair{1, 1}, std::pair{16, 5}}) {
        const std::vector<Image> levels = randomChain(w, h, rng);
        for (Wrap wrap : {Wrap::Repeat, Wrap::ClampToEdge})
            for (Filter filter : {Filter::Trilinear, Filter::Bilinear}) {
                const Texture tex = texture(levels, wrap, filter);
                for (int i = 0; i < 4000; ++i) {
                    const float sx = std::exp2(logScale(rng)), sy = std::exp2(logScale(rng));
                    const QuadCoords q = stepped(coord(rng), coord(rng), sx * coord(rng), sy * coord(rng),
                                                 sx * coord(rng), sy * coord(rng));
                    const QuadColours scalar = detail::sampleQuadScalar(tex, q);
                    ASSERT_TRUE(bitEqual(sampleQuad(tex, q), scalar)) << w << "x" << h << " case " << i;
                    if (avx2Available()) {
                        ASSERT_TRUE(bitEqual(detail::sampleQuadAvx2(tex, q), scalar)) << w << "x" << h << " case " << i;
                    }
                }
            }
    }
}

} // namespace
} // namespace phong::soft

namespace phong::soft {
namespace {

// Four quads in one AVX-512 pass equal four AVX2 calls, red, green and blue bit for bit:
// quads on one mip level pair (the 16-lane path) and quads straddling a level step.
TEST(SamplerTest, FourQuadAvx512PathMatchesTheAvx2PathBitForBit) {
    if (!avx512Available()) GTEST_SKIP() << "this CPU has no AVX-512: the AVX2 sampler runs alone";
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> coord(-3.0f, 3.0f), jitter(0.9f, 1.1f);
    std::uniform_real_distribution<float> logScale(-12.0f, 4.0f);
    // 128 × 32 and 96 × 40: wide levels, whose right edge the quads cross where they repeat.
    for (auto [w, h] : {std::pair{64, 64}, std::pair{37, 23}, std::pair{2, 1}, std::pair{16, 5}, std::pair{128, 32},
                        std::pair{96, 40}}) {
        const std::vector<Image> levels = randomChain(w, h, rng);
        for (Wrap wrap : {Wrap::Repeat, Wrap::ClampToEdge})
            for (Filter filter : {Filter::Trilinear, Filter::Bilinear, Filter::Nearest}) {
                const Texture tex = texture(levels, wrap, filter);
                for (int i = 0; i < 2000; ++i) {
                    // Neighbouring quads: one scale (mostly one level pair), a few percent apart.
                    const float sx = std::exp2(logScale(rng)), sy = std::exp2(logScale(rng));
                    const float s0 = coord(rng), t0 = coord(rng);
                    const float d[4] = {sx * coord(rng), sy * coord(rng), sx * coord(rng), sy * coord(rng)};
                    alignas(64) float s[16], t[16];
                    QuadColours want[4];
                    for (int q = 0; q < 4; ++q) {
                        const float k = jitter(rng);
                        const QuadCoords c = stepped(s0 + 2.0f * float(q) * d[0], t0 + 2.0f * float(q) * d[1], k * d[0],
                                                     k * d[1], k * d[2], k * d[3]);
                        std::memcpy(s + 4 * q, c.s, sizeof c.s);
                        std::memcpy(t + 4 * q, c.t, sizeof c.t);
                        want[q] = detail::sampleQuadAvx2(tex, c);
                    }
                    detail::QuadsRgb got;
                    detail::sampleQuadsAvx512(tex, s, t, got);
                    for (int q = 0; q < 4; ++q) {
                        const bool same = std::memcmp(got.r + 4 * q, want[q].r, sizeof want[q].r) == 0 &&
                                          std::memcmp(got.g + 4 * q, want[q].g, sizeof want[q].g) == 0 &&
                                          std::memcmp(got.b + 4 * q, want[q].b, sizeof want[q].b) == 0;
                        ASSERT_TRUE(same) << w << "x" << h << " wrap " << int(wrap) << " filter " << int(filter)
                                          << " case " << i << " quad " << q;
                    }
                }
            }
    }
}

// The fragment stage computes the packed lanes' LOD inline, in a file compiled with FMA
// contraction (sampler_mip_avx512.hpp keeps its products unfused): the same levels and weights
// as the sampler's own file, bit for bit, over minified, magnified and anisotropic quads.
TEST(FragmentStageAvx512, PackedLodIsTheSamplersBitForBit) {
    if (!avx512Available()) GTEST_SKIP() << "this CPU has no AVX-512: packed lanes are not used";
    std::mt19937 rng(29);
    std::uniform_real_distribution<float> coord(-3.0f, 3.0f), unit(0.0f, 1.0f), logScale(-9.0f, 2.0f);
    int blended = 0;
    for (auto [w, h] : {std::pair{512, 512}, std::pair{37, 23}, std::pair{256, 8}}) {
        const Texture tex = texture(randomChain(w, h, rng), Wrap::Repeat, Filter::Trilinear);
        for (int i = 0; i < 20000; ++i) {
            alignas(64) float s[16], t[16];
            for (int q = 0; q < 4; ++q) {
                const float scale = std::exp2(logScale(rng)); // texture units per pixel
                const QuadCoords c = stepped(coord(rng), coord(rng), scale, scale * (unit(rng) - 0.5f),
                                             scale * (unit(rng) - 0.5f), scale * (0.25f + unit(rng)));
                std::memcpy(s + 4 * q, c.s, sizeof c.s);
                std::memcpy(t + 4 * q, c.t, sizeof c.t);
            }
            alignas(64) std::int32_t level[16], weight[16], packedLevel[16], packedWeight[16];
            detail::quadMipAvx512(tex, s, t, level, weight);
            packedQuadMipForTesting(tex, s, t, packedLevel, packedWeight);
            for (int k = 0; k < 16; ++k) {
                ASSERT_EQ(packedLevel[k], level[k]) << w << "x" << h << " case " << i << " lane " << k;
                ASSERT_EQ(packedWeight[k], weight[k]) << w << "x" << h << " case " << i << " lane " << k;
                blended += weight[k] != 0;
            }
        }
    }
    EXPECT_GT(blended, 100000); // most quads blend two levels: the weights were compared, not only zeros
}

// Packed lanes (the covered pixels of several quads in one vector, each at its quad's level
// and weight) equal their quads' AVX2 texels bit for bit: lanes drawn from 4 quads a few texels
// apart (what the 4 × 16 texel box holds: boxTexels) and from quads far apart (gathers).
TEST(SamplerTest, PackedLanesMatchTheirQuadsTexelsBitForBit) {
    if (!avx512Available()) GTEST_SKIP() << "this CPU has no AVX-512: packed lanes are not used";
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> coord(-3.0f, 3.0f), unit(0.0f, 1.0f), logScale(-8.0f, 1.0f);
    std::uniform_int_distribution<int> anyLane(0, 15);
    for (auto [w, h] : {std::pair{64, 64}, std::pair{37, 23}, std::pair{16, 5}, std::pair{256, 8}}) {
        const std::vector<Image> levels = randomChain(w, h, rng);
        for (Wrap wrap : {Wrap::Repeat, Wrap::ClampToEdge})
            for (Filter filter : {Filter::Trilinear, Filter::Bilinear}) {
                const Texture tex = texture(levels, wrap, filter);
                for (int i = 0; i < 3000; ++i) {
                    const float scale = std::exp2(logScale(rng)); // texture units per pixel
                    const float spread = i % 4 == 0 ? 1.0f : 6.0f / float(w); // far apart, or a few texels
                    const float s0 = coord(rng), t0 = coord(rng);
                    alignas(64) float s[16], t[16];
                    QuadColours want[4];
                    for (int q = 0; q < 4; ++q) {
                        const QuadCoords c = stepped(s0 + spread * unit(rng), t0 + spread * unit(rng), scale,
                                                     0.1f * scale * unit(rng), 0.1f * scale * unit(rng), scale);
                        std::memcpy(s + 4 * q, c.s, sizeof c.s);
                        std::memcpy(t + 4 * q, c.t, sizeof c.t);
                        want[q] = detail::sampleQuadAvx2(tex, c);
                    }
                    alignas(64) std::int32_t level[16], weight[16];
                    detail::quadMipAvx512(tex, s, t, level, weight);
                    alignas(64) float ls[16], lt[16];
                    alignas(64) std::int32_t ll[16], lw[16];
                    int from[16];
                    for (int k = 0; k < 16; ++k) {
                        from[k] = anyLane(rng);
                        ls[k] = s[from[k]], lt[k] = t[from[k]], ll[k] = level[from[k]], lw[k] = weight[from[k]];
                    }
                    detail::QuadsRgb got;
                    detail::sampleLanesAvx512(tex, ls, lt, ll, lw, got);
                    std::uint32_t rgba[16];
                    detail::sampleLaneRowsRgba8Avx512(tex, ls, lt, ll, lw, 1, rgba);
                    for (int k = 0; k < 16; ++k) {
                        const QuadColours& c = want[from[k] / 4];
                        const int p = from[k] % 4;
                        ASSERT_TRUE(got.r[k] == c.r[p] && got.g[k] == c.g[p] && got.b[k] == c.b[p])
                            << w << "x" << h << " wrap " << int(wrap) << " filter " << int(filter) << " case " << i
                            << " lane " << k;
                        const std::uint32_t bytes = std::uint32_t(std::lround(c.r[p] * 255.0f)) |
                                                    std::uint32_t(std::lround(c.g[p] * 255.0f)) << 8 |
                                                    std::uint32_t(std::lround(c.b[p] * 255.0f)) << 16 | 0xFF000000u;
                        ASSERT_EQ(rgba[k], bytes) << "RGBA8, case " << i << " lane " << k;
                    }
                }
            }
    }
}

} // namespace
} // namespace phong::soft
