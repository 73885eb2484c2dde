// Seam welding: coincident vertices share one exact position; normals merge only where smooth.
#include "scene/weld.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <vector>

namespace phong {
namespace {

Mesh fourVertices() {
    Mesh m;
    m.positions = {{1.0f, 2.0f, 3.0f}, {1.00003f, 2.0f, 2.99996f}, {1.0f, 2.0f, 3.00002f}, {1.001f, 2.0f, 3.0f}};
    m.normals = {{0, 1, 0}, glm::normalize(glm::vec3(0.1f, 1, 0)), {1, 0, 0}, {0, 1, 0}};
    return m;
}

TEST(Weld, SnapsVerticesWithinTheToleranceToTheFirstOnesPosition) {
    Mesh m = fourVertices();
    const std::vector<std::uint32_t> all{0, 1, 2, 3};
    EXPECT_EQ(weldCoincidentVertices(m, all), std::size_t(2));
    EXPECT_EQ(m.positions[1], glm::vec3(1.0f, 2.0f, 3.0f));
    EXPECT_EQ(m.positions[2], glm::vec3(1.0f, 2.0f, 3.0f));
    EXPECT_EQ(m.positions[3], glm::vec3(1.001f, 2.0f, 3.0f)); // 1e-3 away: a different point
}

TEST(Weld, AveragesNormalsAcrossSmoothSeamsButKeepsCreases) {
    Mesh m = fourVertices();
    const std::vector<std::uint32_t> all{0, 1, 2, 3};
    weldCoincidentVertices(m, all);
    const glm::vec3 smooth = glm::normalize(glm::vec3(0, 1, 0) + glm::normalize(glm::vec3(0.1f, 1, 0)));
    EXPECT_EQ(m.normals[0], m.normals[1]);
    EXPECT_NEAR(glm::distance(m.normals[0], smooth), 0.0f, 1e-6f);
    EXPECT_EQ(m.normals[2], glm::vec3(1, 0, 0)); // 90° from the others: a crease
    EXPECT_EQ(m.normals[3], glm::vec3(0, 1, 0));
}

TEST(Weld, LeavesVerticesThatAreNotCandidatesAlone) {
    Mesh m = fourVertices();
    const std::vector<std::uint32_t> some{0, 2};
    weldCoincidentVertices(m, some);
    EXPECT_EQ(m.positions[1], glm::vec3(1.00003f, 2.0f, 2.99996f));
    EXPECT_EQ(m.positions[2], glm::vec3(1.0f, 2.0f, 3.0f));
}

} // namespace
} // namespace phong
