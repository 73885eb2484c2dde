// Setup's fill rule: pixels on an edge shared by two triangles are covered exactly once,
// whatever the winding or vertex order (DESIGN.md §2, lp_setup_tri.c).
#include "soft/coverage_probe.hpp"
#include "soft/fragment_stage.hpp"
#include "soft/setup.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace phong::soft {
namespace {

constexpr int kSize = 128; // a power of two: window ↔ NDC round trips are exact

// Snaps to 1/16 pixel so that many pixel centres fall exactly on edges (the ties the fill
// rule must break).
glm::vec2 onGrid(glm::vec2 p) { return glm::round(p * 16.0f) / 16.0f; }

glm::vec2 rotate(glm::vec2 p, float angle) {
    return {p.x * std::cos(angle) - p.y * std::sin(angle), p.x * std::sin(angle) + p.y * std::cos(angle)};
}

// Two triangles per cell of a grid of quads, all turned by `angle` about the viewport centre.
std::vector<glm::vec2> rotatedGrid(float angle, int cells, float extent) {
    std::vector<glm::vec2> tris;
    glm::vec2 centre(kSize * 0.5f);
    float step = 2.0f * extent / float(cells);
    auto corner = [&](int i, int j) {
        return onGrid(centre + rotate(glm::vec2(-extent + step * float(i), -extent + step * float(j)), angle));
    };
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            glm::vec2 a = corner(i, j), b = corner(i + 1, j), c = corner(i + 1, j + 1), d = corner(i, j + 1);
            tris.insert(tris.end(), {a, b, c, a, c, d});
        }
    return tris;
}

TEST(SetupFillRule, RotatedQuadGridCoversNoPixelTwice) {
    for (int r = 0; r < 15; ++r) {
        float angle = float(r) * 0.21f;
        CoverageGrid g = coverageOfWindow(rotatedGrid(angle, 7, 40.0f), kSize, kSize);
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) ASSERT_LE(g.at(x, y), 1) << "rotation " << r << " pixel " << x << "," << y;
    }
}

TEST(SetupFillRule, QuadGridCoveringTheViewportLeavesNoHole) {
    for (int r = 0; r < 15; ++r) {
        float angle = float(r) * 0.21f;
        // Extent √2·64 + margin: the turned grid still covers the whole viewport.
        CoverageGrid g = coverageOfWindow(rotatedGrid(angle, 9, 96.0f), kSize, kSize);
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) ASSERT_EQ(g.at(x, y), 1) << "rotation " << r << " pixel " << x << "," << y;
    }
}

TEST(SetupFillRule, TriangleFansAroundRandomCentresCoverEachPixelOnce) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> pos(20.0f, 108.0f);
    for (int fan = 0; fan < 20; ++fan) {
        glm::vec2 centre = onGrid({pos(rng), pos(rng)});
        const int spokes = 5 + fan % 7;
        std::vector<glm::vec2> ring, tris;
        for (int i = 0; i < spokes; ++i) {
            float a = 2.0f * 3.14159265f * (float(i) + 0.3f * float(fan % 3)) / float(spokes);
            ring.push_back(onGrid(glm::vec2(kSize * 0.5f) + 200.0f * glm::vec2(std::cos(a), std::sin(a))));
        }
        for (int i = 0; i < spokes; ++i) tris.insert(tris.end(), {centre, ring[std::size_t(i)], ring[std::size_t((i + 1) % spokes)]});
        CoverageGrid g = coverageOfWindow(tris, kSize, kSize);
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) ASSERT_EQ(g.at(x, y), 1) << "fan " << fan << " pixel " << x << "," << y;
    }
}

TEST(SetupFillRule, CoverageIgnoresWindingAndVertexRotation) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> pos(-10.0f, 138.0f);
    for (int n = 0; n < 200; ++n) {
        glm::vec2 a = onGrid({pos(rng), pos(rng)}), b = onGrid({pos(rng), pos(rng)}), c = onGrid({pos(rng), pos(rng)});
        CoverageGrid ref = coverageOfWindow({a, b, c}, kSize, kSize);
        EXPECT_EQ(coverageOfWindow({a, c, b}, kSize, kSize).count, ref.count) << "reversed, triangle " << n;
        EXPECT_EQ(coverageOfWindow({b, c, a}, kSize, kSize).count, ref.count) << "rotated, triangle " << n;
        EXPECT_EQ(coverageOfWindow({c, b, a}, kSize, kSize).count, ref.count) << "both, triangle " << n;
    }
}

TEST(SetupFillRule, LeftAndBottomEdgesAreInclusive) {
    // A 4×4 pixel square with corners on pixel centres (GL window coordinates, y up): the
    // centres on its left (x = 2.5) and bottom (y = 2.5) edges are in, right and top out.
    std::vector<glm::vec2> quad = {{2.5f, 2.5f}, {6.5f, 2.5f}, {6.5f, 6.5f}, {2.5f, 2.5f}, {6.5f, 6.5f}, {2.5f, 6.5f}};
    CoverageGrid g = coverageOfWindow(quad, kSize, kSize);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x) EXPECT_EQ(g.at(x, y), (x >= 2 && x <= 5 && y >= 2 && y <= 5) ? 1 : 0) << x << "," << y;
}

TEST(SetupCull, BackAndFrontFollowCounterClockwiseInWindowCoordinates) {
    std::vector<glm::vec2> ccw = {{10, 10}, {50, 10}, {10, 50}}, cw = {{10, 10}, {10, 50}, {50, 10}};
    auto covered = [](const CoverageGrid& g) {
        int n = 0;
        for (int c : g.count) n += c;
        return n;
    };
    EXPECT_GT(covered(coverageOfWindow(ccw, kSize, kSize, Cull::Back)), 0);
    EXPECT_EQ(covered(coverageOfWindow(cw, kSize, kSize, Cull::Back)), 0);
    EXPECT_EQ(covered(coverageOfWindow(ccw, kSize, kSize, Cull::Front)), 0);
    EXPECT_GT(covered(coverageOfWindow(cw, kSize, kSize, Cull::Front)), 0);
}

// What setupTriangle writes (edge, z, bounds, front, small) and the vertex order, bitwise.
bool sameSetup(const SetupTriangle& a, const int ao[3], const SetupTriangle& b, const int bo[3]) {
    for (int i = 0; i < 3; ++i)
        if (a.edge[i].c != b.edge[i].c || a.edge[i].dcdx != b.edge[i].dcdx || a.edge[i].dcdy != b.edge[i].dcdy ||
            ao[i] != bo[i])
            return false;
    return std::memcmp(&a.z, &b.z, sizeof a.z) == 0 && a.minX == b.minX && a.minY == b.minY && a.maxX == b.maxX &&
           a.maxY == b.maxY && a.front == b.front && a.small == b.small;
}

// Triangles of every size a frame can hold — sub-pixel to beyond the viewport — with some
// vertices made NaN, infinite, out of the snap range, repeated or collinear.
glm::vec4 randomVertex(std::mt19937& rng, glm::vec2 centre, float extent) {
    std::uniform_real_distribution<float> offset(-extent, extent), depth(-0.2f, 1.2f), pick(0.0f, 1.0f);
    glm::vec4 v(centre.x + offset(rng), centre.y + offset(rng), depth(rng), 1.0f);
    const float p = pick(rng);
    if (p < 0.01f) v.x = std::numeric_limits<float>::quiet_NaN();
    else if (p < 0.02f) v.y = std::numeric_limits<float>::infinity();
    else if (p < 0.03f) v.x = 20000.0f;
    else if (p < 0.04f) v.y = -70.0f;
    return v;
}

// One triangle of randomVertex's, sometimes of zero area or collinear, around a random centre
// in and beyond a 192 × 160 framebuffer.
void randomTriangle(std::mt19937& rng, glm::vec4 tri[3]) {
    std::uniform_real_distribution<float> pos(-40.0f, 240.0f), pick(0.0f, 1.0f);
    const float extents[] = {0.6f, 1.5f, 3.0f, 8.0f, 30.0f, 400.0f};
    const glm::vec2 centre(pos(rng), pos(rng));
    const float extent = extents[std::size_t(rng() % 6)];
    for (int i = 0; i < 3; ++i) tri[i] = randomVertex(rng, centre, extent);
    if (pick(rng) < 0.05f) tri[2] = tri[0];                            // zero area
    if (pick(rng) < 0.05f) tri[2] = tri[0] + 2.0f * (tri[1] - tri[0]); // collinear
}

// A batch's result against the scalar setup of each of its first `count` triangles: the same
// kept set, and each kept one's record, packed in lane order, and vertex order.
void expectScalarSetup(const glm::vec4 (*window)[3], int count, unsigned bits, const SetupTriangle* batch,
                       const int (*batchOrder)[3], Cull cull, int width, int height, bool msaa, int& kept) {
    for (int t = 0; t < count; ++t) {
        SetupTriangle one;
        int order[3];
        const bool keep = (msaa ? setupTriangleMsaa : setupTriangle)(window[t], cull, width, height, one, order);
        ASSERT_EQ(keep, ((bits >> t) & 1u) != 0) << "lane " << t;
        if (keep) {
            const int packed = __builtin_popcount(bits & ((1u << t) - 1u)); // kept lanes before t
            ASSERT_TRUE(sameSetup(one, order, batch[packed], batchOrder[t])) << "lane " << t;
        }
        kept += keep;
    }
}

TEST(SetupAvx2, EightAtOnceSetsUpExactlyAsTheScalarSetupAt1xAnd4x) {
    if (!avx2Available()) GTEST_SKIP() << "this CPU has no AVX2: only the scalar setup runs";
    std::mt19937 rng(17);
    int kept = 0, tested = 0;
    for (bool msaa : {false, true}) // setupTriangle's results, and setupTriangleMsaa's
        for (Cull cull : {Cull::None, Cull::Back, Cull::Front})
            for (auto [width, height] : {std::pair{192, 160}, std::pair{1, 1}, std::pair{64, 7}})
                for (int group = 0; group < 1500; ++group) {
                    glm::vec4 window[8][3];
                    for (auto& tri : window) randomTriangle(rng, tri);
                    SetupTriangle batch[8];
                    int batchOrder[8][3];
                    const unsigned bits = setupTrianglesAvx2(window, cull, width, height, batch, batchOrder, msaa);
                    expectScalarSetup(window, 8, bits, batch, batchOrder, cull, width, height, msaa, kept);
                    ASSERT_FALSE(HasFatalFailure()) << "group " << group;
                    tested += 8;
                }
    EXPECT_GT(kept, 6000) << tested; // plenty of kept triangles were compared, not only rejections
}

// The 16-lane setup on full and partial groups (count 1–16: the lanes past it hold triangles
// that would be kept, and must not be).
TEST(SetupAvx512, SixteenAtOnceSetsUpExactlyAsTheScalarSetupAt1xAnd4x) {
    if (!avx512Available()) GTEST_SKIP() << "this CPU has no AVX-512: the 16-lane setup never runs";
    std::mt19937 rng(23);
    const glm::vec4 inside[3] = {{-5, -5, 0.5f, 1}, {60, -5, 0.5f, 1}, {-5, 60, 0.5f, 1}}; // front, kept in all sizes
    int kept = 0, tested = 0;
    for (bool msaa : {false, true})
        for (Cull cull : {Cull::None, Cull::Back, Cull::Front})
            for (auto [width, height] : {std::pair{192, 160}, std::pair{1, 1}, std::pair{64, 7}})
                for (int group = 0; group < 800; ++group) {
                    const int count = group % 4 == 3 ? 1 + int(rng() % 16) : 16;
                    glm::vec4 window[16][3];
                    for (int t = 0; t < 16; ++t) {
                        if (t < count)
                            randomTriangle(rng, window[t]);
                        else
                            for (int i = 0; i < 3; ++i)
                                window[t][i] = inside[cull == Cull::Front ? 2 - i : i]; // not culled
                    }
                    SetupTriangle batch[16];
                    int batchOrder[16][3];
                    const unsigned bits =
                        setupTrianglesAvx512(window, count, cull, width, height, batch, batchOrder, msaa);
                    ASSERT_EQ(bits >> count, 0u) << "group " << group;
                    expectScalarSetup(window, count, bits, batch, batchOrder, cull, width, height, msaa, kept);
                    ASSERT_FALSE(HasFatalFailure()) << "group " << group;
                    tested += count;
                }
    EXPECT_GT(kept, 8000) << tested; // plenty of kept triangles were compared, not only rejections
}

} // namespace
} // namespace phong::soft
