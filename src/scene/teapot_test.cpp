// The teapot: Newell's 32 patches tessellated into the chapter's teapot, with sound normals,
// consistent winding and crack-free seams.
#include "scene/teapot.hpp"

#include <phong/error.hpp>
#include <phong/mesh.hpp>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace phong {
namespace {

using teapot_data::Part;

constexpr int kLevel = 8; // enough to exercise every patch; the default of 16 is checked below too

const Mesh& teapot() {
    static const Mesh mesh = makeTeapot(kLevel);
    return mesh;
}

glm::vec3 at(int patch, int row, int col) { return teapot().positions[teapotVertex(kLevel, patch, row, col)]; }
glm::vec3 normalAt(int patch, int row, int col) { return teapot().normals[teapotVertex(kLevel, patch, row, col)]; }

TEST(Teapot, IsNewellsThirtyTwoPatches) {
    EXPECT_EQ(kTeapotPatchCount, 32);
    EXPECT_EQ(teapot().positions.size(), std::size_t(32) * teapotVerticesPerPatch(kLevel));
    EXPECT_EQ(teapot().uvs.size(), teapot().positions.size());
    EXPECT_EQ(teapot().normals.size(), teapot().positions.size());
}

TEST(Teapot, HasTwoTrianglesPerQuadOfEveryPatch) {
    for (int level : {1, 3, kLevel, kTeapotDefaultLevel})
        EXPECT_EQ(makeTeapot(level).triangleCount(), std::size_t(32 * level * level * 2)) << "level " << level;
    EXPECT_EQ(makeTeapot().triangleCount(), std::size_t(32 * 16 * 16 * 2));
}

TEST(Teapot, BoundingBoxIsTheChaptersTeapotCentredOnTheOrigin) {
    for (int level : {kLevel, kTeapotDefaultLevel}) {
        const Bounds b = bounds(makeTeapot(level));
        EXPECT_NEAR(b.max.x, 16.1f, 0.05f);
        EXPECT_NEAR(b.min.x, -16.1f, 0.05f);
        EXPECT_NEAR(b.max.y, 7.9f, 0.05f);
        EXPECT_NEAR(b.min.y, -7.9f, 0.05f);
        EXPECT_NEAR(b.max.z, 10.0f, 0.05f);
        EXPECT_NEAR(b.min.z, -10.0f, 0.05f);
        EXPECT_NEAR(glm::length(b.centre()), 0.0f, 1e-4f);
    }
}

TEST(Teapot, EveryNormalIsFiniteAndUnitLength) {
    for (int level : {1, 2, kLevel, kTeapotDefaultLevel}) {
        const Mesh m = makeTeapot(level);
        for (glm::vec3 n : m.normals) {
            ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z)) << "level " << level;
            ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << "level " << level;
        }
    }
}

TEST(Teapot, BodyNormalsPointAwayFromTheAxis) {
    const glm::vec3 top = at(20, 0, 0); // the knob's pole lies on the axis of revolution
    int checked = 0;
    for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
        const Part part = teapot_data::partOf(patch);
        if (part != Part::UpperBody && part != Part::LowerBody) continue;
        for (int row = 0; row <= kLevel; ++row)
            for (int col = 0; col <= kLevel; ++col, ++checked) {
                const glm::vec3 p = at(patch, row, col);
                EXPECT_GT(glm::dot(normalAt(patch, row, col), p - glm::vec3(top.x, p.y, top.z)), 0.0f)
                    << "patch " << patch << " (" << row << ", " << col << ")";
            }
    }
    EXPECT_EQ(checked, 8 * (kLevel + 1) * (kLevel + 1));
}

TEST(Teapot, PolesPointAlongTheAxis) {
    for (int patch = 20; patch < 24; ++patch) EXPECT_NEAR(normalAt(patch, 0, 0).y, 1.0f, 1e-5f);  // knob top
    for (int patch = 28; patch < 32; ++patch) EXPECT_NEAR(normalAt(patch, 0, 0).y, -1.0f, 1e-5f); // bottom
}

// Every patch's rows are arcs around a tube (the pot, the spout, the handle): outward is away
// from the midpoint of the arc's two ends. The rim is the exception: its columns are a loop
// over the lip (inner edge, top, outer edge), and outward is away from the middle of that loop,
// which is why the lip's inner face rightly faces the axis. Flat parts contribute zero, so it is
// the sum over the patch that must be positive.
TEST(Teapot, EveryPatchFacesOutOfItsTube) {
    for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
        const bool lip = teapot_data::partOf(patch) == Part::Rim;
        double outward = 0.0;
        for (int row = 0; row <= kLevel; ++row) {
            for (int col = 0; col <= kLevel; ++col) {
                const glm::vec3 mid = lip ? 0.5f * (at(patch, 0, col) + at(patch, kLevel, col))
                                          : 0.5f * (at(patch, row, 0) + at(patch, row, kLevel));
                outward += glm::dot(normalAt(patch, row, col), at(patch, row, col) - mid);
            }
        }
        EXPECT_GT(outward, 0.0) << "patch " << patch;
    }
}

TEST(Teapot, WindingAgreesWithTheNormals) {
    const Mesh& m = teapot();
    std::size_t agree = 0, solid = 0;
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const std::uint32_t i0 = m.indices[3 * t], i1 = m.indices[3 * t + 1], i2 = m.indices[3 * t + 2];
        const glm::vec3 c = glm::cross(m.positions[i1] - m.positions[i0], m.positions[i2] - m.positions[i0]);
        if (glm::length(c) < 1e-8f) continue; // the slivers at the poles have no direction
        ++solid;
        agree += glm::dot(c, m.normals[i0] + m.normals[i1] + m.normals[i2]) > 0.0f ? 1 : 0;
    }
    EXPECT_GT(solid, m.triangleCount() * 9 / 10);
    EXPECT_GE(double(agree), 0.99 * double(solid));
}

TEST(Teapot, CoincidentSeamVerticesAreBitIdentical) {
    const Mesh& m = teapot();
    std::size_t pairs = 0, shared = 0;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        for (std::size_t j = i + 1; j < m.positions.size(); ++j) {
            if (glm::distance(m.positions[i], m.positions[j]) > 1e-4f) continue;
            ++pairs;
            EXPECT_EQ(std::memcmp(&m.positions[i], &m.positions[j], sizeof(glm::vec3)), 0) << i << " vs " << j;
            if (glm::dot(m.normals[i], m.normals[j]) > 0.99f) {
                ++shared; // a smooth seam: both sides must shade alike
                EXPECT_EQ(m.normals[i], m.normals[j]) << i << " vs " << j;
            }
        }
    }
    // Each patch meets its neighbours along all four sides, so there are many such pairs.
    EXPECT_GT(pairs, std::size_t(32 * 2 * kLevel));
    EXPECT_GT(shared, pairs / 2);
}

TEST(Teapot, UvsArePerPatchUnitSquares) {
    for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
        EXPECT_EQ(teapot().uvs[teapotVertex(kLevel, patch, 0, 0)], glm::vec2(0.0f, 0.0f));
        EXPECT_EQ(teapot().uvs[teapotVertex(kLevel, patch, kLevel, kLevel)], glm::vec2(1.0f, 1.0f));
        EXPECT_EQ(teapot().uvs[teapotVertex(kLevel, patch, 0, kLevel)], glm::vec2(1.0f, 0.0f));
    }
}

TEST(Teapot, LevelOutOfRangeIsAUsageError) {
    for (int level : {0, -3, kTeapotMaxLevel + 1}) {
        try {
            (void)makeTeapot(level);
            ADD_FAILURE() << "level " << level << " accepted";
        } catch (const Error& e) {
            EXPECT_EQ(e.code(), ExitCode::Usage);
        }
    }
}

} // namespace
} // namespace phong
