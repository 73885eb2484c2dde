// Mesh helpers: bounds, and smooth normals weighted by face area.
#include <phong/mesh.hpp>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace phong {
namespace {

void expectNear(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-6f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(Bounds, EnclosesEveryPositionExactly) {
    Mesh m;
    m.positions = {{1.0f, -2.0f, 3.0f}, {-4.0f, 5.0f, 0.5f}, {0.0f, 0.0f, -6.0f}};
    const Bounds b = bounds(m);
    EXPECT_EQ(b.min, glm::vec3(-4.0f, -2.0f, -6.0f));
    EXPECT_EQ(b.max, glm::vec3(1.0f, 5.0f, 3.0f));
    EXPECT_EQ(b.centre(), glm::vec3(-1.5f, 1.5f, -1.5f));
}

TEST(Bounds, OfAnEmptyMeshIsTheOrigin) {
    const Bounds b = bounds(Mesh{});
    EXPECT_EQ(b.min, glm::vec3(0.0f));
    EXPECT_EQ(b.max, glm::vec3(0.0f));
}

TEST(SmoothNormals, WeightFacesByTheirArea) {
    // Vertex 0 is shared by a triangle of area 2 facing +z and one of area ½ facing +y.
    Mesh m;
    m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 1}, {1, 0, 0}};
    m.indices = {0, 1, 2, 0, 3, 4};
    computeSmoothNormals(m);
    ASSERT_EQ(m.normals.size(), m.positions.size());
    expectNear(m.normals[0], glm::normalize(glm::vec3(0, 1, 4))); // not (0,1,1)/√2, the unweighted mean
    expectNear(m.normals[1], {0, 0, 1});
    expectNear(m.normals[3], {0, 1, 0});
}

TEST(SmoothNormals, FollowCounterClockwiseWinding) {
    Mesh m;
    m.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}}; // counter-clockwise seen from +y
    m.indices = {0, 1, 2};
    computeSmoothNormals(m);
    for (glm::vec3 n : m.normals) expectNear(n, {0, 1, 0});
}

TEST(SmoothNormals, UntouchedOrCancellingVerticesGetUpNotZero) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {5, 5, 5}};
    m.indices = {0, 1, 2, 0, 2, 1}; // the same triangle both ways round: the sums cancel
    computeSmoothNormals(m);
    for (glm::vec3 n : m.normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
}

} // namespace
} // namespace phong
