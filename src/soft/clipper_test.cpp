// The clipper: triangles crossing any frustum plane keep exactly the coverage of their
// inside part, and no input — NaN, Inf, 1e30, w ≤ 0 — crashes or covers a pixel outside
// the viewport.
#include "soft/coverage_probe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace phong::soft {
namespace {

constexpr int kW = 96, kH = 64;

// The reference: homogeneous rasterization in double. A pixel centre (X, Y) in NDC is in
// the clipped triangle iff M·b = (X, Y, 1) has b ≥ 0 (M = the vertices' x, y, w as columns),
// which puts the point in front of the eye, and its z_ndc = Σ b_i z_i lies in [−1, 1].
int referenceAt(const glm::vec4 v[3], double px, double py) {
    double X = px / (kW * 0.5) - 1.0, Y = py / (kH * 0.5) - 1.0;
    double m[3][3] = {{v[0].x, v[1].x, v[2].x}, {v[0].y, v[1].y, v[2].y}, {v[0].w, v[1].w, v[2].w}};
    double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (det == 0.0) return 0;
    double r[3] = {X, Y, 1.0}, b[3];
    for (int k = 0; k < 3; ++k) { // Cramer's rule
        double c[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) c[i][j] = j == k ? r[i] : m[i][j];
        b[k] = (c[0][0] * (c[1][1] * c[2][2] - c[1][2] * c[2][1]) - c[0][1] * (c[1][0] * c[2][2] - c[1][2] * c[2][0]) +
                c[0][2] * (c[1][0] * c[2][1] - c[1][1] * c[2][0])) / det;
    }
    if (b[0] < 0 || b[1] < 0 || b[2] < 0) return 0;
    double z = b[0] * v[0].z + b[1] * v[1].z + b[2] * v[2].z;
    return z >= -1.0 && z <= 1.0 ? 1 : 0;
}

// Pixels whose centre is within 0.02 px of an edge (or of the near/far cut) may go either
// way after the 8-bit snap; the others must match.
int unambiguousReference(const glm::vec4 v[3], int x, int y) {
    double cx = x + 0.5, cy = y + 0.5, e = 0.02;
    int r = referenceAt(v, cx, cy);
    for (auto [dx, dy] : {std::pair{e, 0.0}, {-e, 0.0}, {0.0, e}, {0.0, -e}})
        if (referenceAt(v, cx + dx, cy + dy) != r) return -1;
    return r;
}

TEST(Clipper, ClippedTriangleCoversExactlyItsInsidePart) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> ndc(-3.0f, 3.0f), w(0.2f, 16.0f), zin(-0.9f, 0.9f);
    int checked = 0;
    for (int n = 0; n < 300; ++n) {
        glm::vec4 v[3];
        int outside = 1 + n % 3; // 1–3 vertices beyond some plane
        for (int i = 0; i < 3; ++i) {
            float wi = w(rng);
            bool out = i < outside;
            glm::vec3 p = out ? glm::vec3(ndc(rng), ndc(rng), ndc(rng)) : glm::vec3(ndc(rng) / 3, ndc(rng) / 3, zin(rng));
            v[i] = glm::vec4(p * wi, wi);
        }
        CoverageGrid g = coverageOfClip({v[0], v[1], v[2]}, kW, kH);
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                int ref = unambiguousReference(v, x, y);
                if (ref < 0) continue;
                ++checked;
                ASSERT_EQ(g.at(x, y), ref) << "triangle " << n << " pixel " << x << "," << y;
            }
    }
    EXPECT_GT(checked, 300 * kW * kH / 2);
}

TEST(Clipper, TrianglesBehindTheEyeCoverNothing) {
    glm::vec4 a(-1, -1, 0, -1), b(1, -1, 0, -2), c(0, 1, 0, -1);
    CoverageGrid g = coverageOfClip({a, b, c}, kW, kH);
    for (int count : g.count) EXPECT_EQ(count, 0);
}

TEST(Clipper, HostileVerticesNeverCrashOrCoverOutsideTheViewport) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const float values[] = {0.0f, 1.0f, -1.0f, 0.5f, 1e30f, -1e30f, inf, -inf, nan, 1e-30f, -0.0f};
    std::mt19937 rng(5);
    std::uniform_int_distribution<std::size_t> pick(0, std::size(values) - 1);
    std::vector<glm::vec4> tris;
    for (int n = 0; n < 3000; ++n) tris.emplace_back(values[pick(rng)], values[pick(rng)], values[pick(rng)], values[pick(rng)]);
    CoverageGrid g = coverageOfClip(tris, kW, kH); // counts only exist inside the viewport
    EXPECT_EQ(g.count.size(), std::size_t(kW * kH));
    // A triangle with a NaN or infinite vertex covers nothing.
    glm::vec4 ok(0, 0, 0, 1);
    for (float bad : {nan, inf, -inf}) {
        CoverageGrid h = coverageOfClip({glm::vec4(bad, 0, 0, 1), ok + glm::vec4(0.5f, 0, 0, 0), ok + glm::vec4(0, 0.5f, 0, 0)}, kW, kH);
        for (int count : h.count) ASSERT_EQ(count, 0);
    }
}

} // namespace
} // namespace phong::soft
