// The simple built-ins: counts, bounds, unit normals, and counter-clockwise winding from outside.
#include <phong/error.hpp>
#include <phong/mesh.hpp>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

namespace phong {
namespace {

glm::vec3 faceCross(const Mesh& m, std::size_t t) {
    const glm::vec3 a = m.positions[m.indices[3 * t]];
    return glm::cross(m.positions[m.indices[3 * t + 1]] - a, m.positions[m.indices[3 * t + 2]] - a);
}

void expectUnitNormals(const Mesh& m) {
    ASSERT_EQ(m.normals.size(), m.positions.size());
    ASSERT_EQ(m.uvs.size(), m.positions.size());
    for (glm::vec3 n : m.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
}

// Convex and centred on the origin: outward is away from the origin, for both the winding
// (cross of the edges) and the normals of the triangle's corners.
void expectOutwardCounterClockwise(const Mesh& m) {
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const glm::vec3 c = faceCross(m, t);
        const glm::vec3 centroid =
            (m.positions[m.indices[3 * t]] + m.positions[m.indices[3 * t + 1]] + m.positions[m.indices[3 * t + 2]]) /
            3.0f;
        ASSERT_GT(glm::length(c), 0.0f) << "zero-area triangle " << t;
        EXPECT_GT(glm::dot(c, centroid), 0.0f) << "triangle " << t;
        for (int k = 0; k < 3; ++k) EXPECT_GT(glm::dot(c, m.normals[m.indices[3 * t + k]]), 0.0f) << "triangle " << t;
    }
}

TEST(Sphere, HasOneTrianglePerPoleQuadAndTwoElsewhere) {
    const Mesh m = makeSphere(3.0f, 8, 12);
    EXPECT_EQ(m.positions.size(), std::size_t(9 * 13)); // the seam column is duplicated
    EXPECT_EQ(m.triangleCount(), std::size_t(12 * (2 * 8 - 2)));
}

TEST(Sphere, NormalsAreAnalyticAndUnit) {
    const Mesh m = makeSphere(3.0f, 8, 12);
    expectUnitNormals(m);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_NEAR(glm::distance(m.normals[i], m.positions[i] / 3.0f), 0.0f, 1e-6f);
        EXPECT_NEAR(glm::length(m.positions[i]), 3.0f, 1e-5f);
    }
}

TEST(Sphere, IsWoundCounterClockwiseFromOutside) { expectOutwardCounterClockwise(makeSphere(3.0f, 8, 12)); }

TEST(Sphere, UvStartsAtTheNorthPoleAndTheSeamDoesNotWrap) {
    const int rings = 8, segments = 12;
    const Mesh m = makeSphere(3.0f, rings, segments);
    EXPECT_EQ(m.uvs.front(), glm::vec2(0.0f, 0.0f));
    EXPECT_EQ(m.positions.front(), glm::vec3(0.0f, 3.0f, 0.0f));
    EXPECT_EQ(m.uvs.back(), glm::vec2(1.0f, 1.0f));
    for (int ring = 0; ring <= rings; ++ring) {
        const std::size_t first = std::size_t(ring * (segments + 1)), last = first + std::size_t(segments);
        EXPECT_NEAR(glm::distance(m.positions[first], m.positions[last]), 0.0f, 1e-5f);
        EXPECT_EQ(m.uvs[first].x, 0.0f);
        EXPECT_EQ(m.uvs[last].x, 1.0f);
    }
    for (std::size_t t = 0; t < m.triangleCount(); ++t)
        for (int k = 0; k < 3; ++k) // no triangle spans more than one segment in u
            EXPECT_LE(std::abs(m.uvs[m.indices[3 * t + k]].x - m.uvs[m.indices[3 * t + (k + 1) % 3]].x),
                      1.0f / float(segments) + 1e-6f);
}

TEST(Sphere, BoundsAreTheRadius) {
    const Bounds b = bounds(makeSphere(12.0f, 64, 128));
    EXPECT_NEAR(b.min.y, -12.0f, 1e-5f);
    EXPECT_NEAR(b.max.y, 12.0f, 1e-5f);
    EXPECT_NEAR(b.max.x, 12.0f, 1e-5f);
    EXPECT_NEAR(b.min.z, -12.0f, 1e-3f); // only reached at a vertex when segments/4 is whole: it is
}

TEST(Cube, HasFourVerticesAndTwoTrianglesPerFace) {
    const Mesh m = makeCube(2.0f);
    EXPECT_EQ(m.positions.size(), std::size_t(24));
    EXPECT_EQ(m.triangleCount(), std::size_t(12));
    const Bounds b = bounds(m);
    EXPECT_EQ(b.min, glm::vec3(-2.0f));
    EXPECT_EQ(b.max, glm::vec3(2.0f));
}

TEST(Cube, HasAxisFaceNormalsAndOutwardWinding) {
    const Mesh m = makeCube(2.0f);
    expectUnitNormals(m);
    std::set<std::pair<int, int>> axes; // (axis, sign) of each face
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec3 n = m.normals[i];
        const int axis = std::abs(n.x) == 1.0f ? 0 : std::abs(n.y) == 1.0f ? 1 : 2;
        ASSERT_EQ(std::abs(n[axis]), 1.0f);
        EXPECT_EQ(m.positions[i][axis], 2.0f * n[axis]); // the vertex lies on its face
        axes.insert({axis, n[axis] > 0 ? 1 : -1});
    }
    EXPECT_EQ(axes.size(), std::size_t(6));
    expectOutwardCounterClockwise(m);
}

TEST(Cube, EachFaceCoversTheWholeTexture) {
    const Mesh m = makeCube(1.0f);
    for (std::size_t face = 0; face < 6; ++face) {
        std::set<std::pair<float, float>> corners;
        for (std::size_t k = 0; k < 4; ++k) corners.insert({m.uvs[4 * face + k].x, m.uvs[4 * face + k].y});
        EXPECT_EQ(corners, (std::set<std::pair<float, float>>{{0, 0}, {0, 1}, {1, 0}, {1, 1}}));
    }
}

TEST(Plane, IsTwoTrianglesFacingUp) {
    const Mesh m = makePlane(20.0f);
    EXPECT_EQ(m.positions.size(), std::size_t(4));
    EXPECT_EQ(m.triangleCount(), std::size_t(2));
    expectUnitNormals(m);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(m.positions[i].y, 0.0f);
        EXPECT_EQ(m.normals[i], glm::vec3(0, 1, 0));
    }
    for (std::size_t t = 0; t < 2; ++t) EXPECT_GT(faceCross(m, t).y, 0.0f); // counter-clockwise from +y
    const Bounds b = bounds(m);
    EXPECT_EQ(b.min, glm::vec3(-20.0f, 0.0f, -20.0f));
    EXPECT_EQ(b.max, glm::vec3(20.0f, 0.0f, 20.0f));
}

TEST(Plane, UvOriginIsTheFarLeftCornerSeenFromAbove) {
    // Seen from +y with −z up the screen, the texture's first row is the far (−z) edge.
    const Mesh m = makePlane(1.0f);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(m.uvs[i].x, (m.positions[i].x + 1.0f) * 0.5f);
        EXPECT_EQ(m.uvs[i].y, (m.positions[i].z + 1.0f) * 0.5f);
    }
}

TEST(Shapes, NonPositiveSizesAreUsageErrors) {
    EXPECT_THROW(makeSphere(0.0f), Error);
    EXPECT_THROW(makeSphere(1.0f, 1, 8), Error);
    EXPECT_THROW(makeCube(-1.0f), Error);
    EXPECT_THROW(makePlane(std::nanf("")), Error);
}

} // namespace
} // namespace phong
