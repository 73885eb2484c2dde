// The soft back end's shadow maps at chosen world points: no acne on lit surfaces (the top
// and the lit side of a cube, a plane under a grazing sun), no peter-panning where the cube
// meets the plane, llvmpipe's polygon offset and its 2×2 percentage-closer weights.
#include "scene/shadow_frustum.hpp"
#include "soft/shadow_map.hpp"
#include "support/quality_scenes.hpp"

#include <gtest/gtest.h>

#include <random>

namespace phong::soft {
namespace {

std::vector<ShadowMap> mapsOf(const Scene& scene, int size = 2048) {
    std::vector<const Mesh*> meshes;
    for (const Object& o : scene.objects) meshes.push_back(o.mesh.get());
    RenderOptions options;
    options.shadows = true;
    options.shadowSize = size;
    ThreadPool pool(2);
    return renderShadowMaps(scene, meshes, options, pool);
}

TEST(ShadowMap, LitSurfacesAreLitAndTheContactShadowReachesTheCube) {
    const std::vector<ShadowMap> maps = mapsOf(testing::cubeOnPlaneUnderSun());
    ASSERT_EQ(maps.size(), 1u);
    const ShadowMap& sun = maps[0];
    EXPECT_EQ(shadowFactorAt(sun, {0.0f, 10.0f, 0.0f}), 1.0f);    // the cube's top
    EXPECT_EQ(shadowFactorAt(sun, {-5.0f, 5.0f, 1.0f}), 1.0f);    // its −x side, facing the sun
    EXPECT_EQ(shadowFactorAt(sun, {-20.0f, 0.0f, -20.0f}), 1.0f); // the plane, far from the cube
    EXPECT_EQ(shadowFactorAt(sun, {8.0f, 0.0f, -1.0f}), 0.0f);    // the plane in the cube's shadow
    // A quarter unit from the cube's base on its shadow side (about 8 texels): still shadowed.
    EXPECT_EQ(shadowFactorAt(sun, {5.25f, 0.0f, 0.0f}), 0.0f);
}

TEST(ShadowMap, AGrazingSunShadowsNoPointOfThePlane) {
    const std::vector<ShadowMap> maps = mapsOf(testing::planeUnderGrazingSun());
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> coord(-29.0f, 29.0f);
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 p{coord(rng), 0.0f, coord(rng)};
        ASSERT_EQ(shadowFactorAt(maps[0], p), 1.0f) << p.x << ", " << p.z;
    }
}

TEST(ShadowMap, OnlyDirectionalAndSpotLightsCast) {
    Scene scene = testing::cubeOnPlaneUnderSun();
    Light point;
    point.type = LightType::Point;
    point.castsShadow = true;
    scene.lights.push_back(point);
    const std::vector<ShadowMap> maps = mapsOf(scene, 64);
    EXPECT_EQ(maps[0].size, 64);
    EXPECT_EQ(maps[1].size, 0);
}

// llvmpipe: units · 2/(2^24 − 1) + max(|dz/dx|, |dz/dy|) · factor.
TEST(ShadowMap, PolygonOffsetIsLlvmpipes) {
    const glm::vec4 a{0, 0, 0.5f, 1}, b{10, 0, 0.6f, 1}, c{0, 20, 0.5f, 1};
    EXPECT_FLOAT_EQ(polygonOffset(a, b, c, 0.0f, 1.0f), float(2.0 / 16777215.0));
    EXPECT_NEAR(polygonOffset(a, b, c, 2.0f, 0.0f), 0.02f, 1e-7f); // dz/dx = 0.01, dz/dy = 0
}

// 2×2 PCF: the texels left of the sample are lit and right of it shadowed; the weight of the
// lit column is 1 − frac(s·N − 0.5).
TEST(ShadowMap, PercentageCloserFilteringWeightsTheFourComparisons) {
    ShadowMap map;
    map.size = 4;
    map.depth.assign(16, 0);
    for (int y = 0; y < 4; ++y) map.depth[std::size_t(y * 4)] = map.depth[std::size_t(y * 4 + 1)] = 0xFFFFFF;
    EXPECT_EQ(shadowCompare(map, 0.125f, 0.5f, 0.5f), 1.0f);         // texel column 0 centre
    EXPECT_EQ(shadowCompare(map, 0.875f, 0.5f, 0.5f), 0.0f);         // texel column 3 centre
    EXPECT_FLOAT_EQ(shadowCompare(map, 0.4375f, 0.5f, 0.5f), 0.75f); // u = 1.25: ¾ of column 1, ¼ of column 2
    EXPECT_EQ(shadowCompare(map, 0.4375f, 0.5f, -3.0f), 1.0f);       // a reference below 0 is clamped to 0
}

} // namespace
} // namespace phong::soft
