// Setup's fill rule: pixels on an edge shared by two triangles are covered exactly once,
// whatever the winding or vertex order (DESIGN.md §2, lp_setup_tri.c).
#include "soft/coverage_probe.hpp"

#include <gtest/gtest.h>

#include <cmath>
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

} // namespace
} // namespace phong::soft
