// Polygon triangulation: convex polygons keep their fan; concave ones are ear-clipped so that
// the triangles cover exactly the polygon (their areas sum to its area) with its winding.
#include "scene/polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace phong {
namespace {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

// Signed area of each triangle along `normal`.
std::vector<float> areas(const std::vector<glm::vec3>& p, const Triangles& t, glm::vec3 normal) {
    std::vector<float> out;
    for (const auto& tri : t)
        out.push_back(0.5f * glm::dot(glm::cross(p[tri[1]] - p[tri[0]], p[tri[2]] - p[tri[0]]), normal));
    return out;
}

TEST(Triangulate, ConvexPolygonIsTheFan) {
    std::vector<glm::vec3> square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    Triangles t;
    EXPECT_TRUE(triangulate(square, t));
    EXPECT_EQ(t, (Triangles{{0, 1, 2}, {0, 2, 3}}));
}

// An arrow head pointing up, notch at the bottom, in the x = 1 plane and wound clockwise there
// seen from +x (so facing −x): a fan from corner 0 would cover the notch.
TEST(Triangulate, ConcavePolygonIsEarClippedInItsPlaneWithItsWinding) {
    std::vector<glm::vec3> arrow{{1, 0, 0}, {1, 1, 1}, {1, 0, 2}, {1, 2, 1}};
    // Seen along the polygon: (z, y) = (0,0) (1,1) (2,0) (1,2): the notch is corner 1.
    Triangles t;
    EXPECT_TRUE(triangulate(arrow, t));
    ASSERT_EQ(t.size(), 2u);
    float total = 0.0f;
    for (float a : areas(arrow, t, {-1, 0, 0})) {
        EXPECT_GT(a, 0.0f); // every triangle faces −x, like the polygon
        total += a;
    }
    EXPECT_FLOAT_EQ(total, 1.0f); // the arrow's area: 2·2/2 − 2·1/2
}

TEST(Triangulate, StarWithFiveNotchesCoversItsAreaOnce) {
    std::vector<glm::vec3> star;
    for (int i = 0; i < 10; ++i) {
        float r = i % 2 ? 0.4f : 1.0f, a = float(i) * 0.6283185f;
        star.push_back({r * std::cos(a), r * std::sin(a), 0.0f});
    }
    Triangles t;
    EXPECT_TRUE(triangulate(star, t));
    EXPECT_EQ(t.size(), 8u);
    float total = 0.0f, expected = 0.0f;
    for (float a : areas(star, t, {0, 0, 1})) {
        EXPECT_GT(a, 0.0f);
        total += a;
    }
    for (int i = 0; i < 10; ++i) expected += 0.5f * glm::cross(star[i], star[(i + 1) % 10]).z;
    EXPECT_NEAR(total, expected, 1e-5f);
}

TEST(Triangulate, HugeConcavePolygonIsAFanAndSaysSo) {
    std::vector<glm::vec3> comb;
    for (std::size_t i = 0; i <= kMaxEarClippedCorners; ++i) comb.push_back({float(i), i % 2 ? 1.0f : 2.0f, 0.0f});
    comb.push_back({float(kMaxEarClippedCorners), 0.0f, 0.0f});
    comb.push_back({0.0f, 0.0f, 0.0f});
    Triangles t;
    EXPECT_FALSE(triangulate(comb, t));
    EXPECT_EQ(t.size(), comb.size() - 2);
}

} // namespace
} // namespace phong
