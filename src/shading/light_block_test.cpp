// makeLightBlock: each phong::Light lands in its std140 slot unchanged, the count is set,
// and more lights than the block holds is refused. (The offsets themselves are checked at
// compile time by light_block.hpp and against the driver by src/gl/light_block_test.cpp.)
#include "shading/light_block.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace phong::shading {
namespace {

TEST(LightBlock, CopiesEveryFieldOfEveryLightIntoItsSlot) {
    std::vector<Light> lights(3);
    lights[1].type = LightType::Point;
    lights[1].position = {1, 2, 3};
    lights[1].attenuation = {1.0f, 0.5f, 0.25f};
    lights[2].type = LightType::Spot;
    lights[2].direction = {0, 2, 0}; // copied as given: the shader normalizes, as phong.hpp does
    lights[2].diffuse = {0.1f, 0.2f, 0.3f};
    lights[2].specular = {0.4f, 0.5f, 0.6f};
    lights[2].ambient = {0.7f, 0.8f, 0.9f};
    lights[2].spotDirection = {0, 0, -3};
    lights[2].cosInner = 0.95f;
    lights[2].cosOuter = 0.75f;
    LightBlockStd140 block = makeLightBlock(lights);
    EXPECT_EQ(block.lightCount, 3);
    EXPECT_EQ(block.lights[0].type, 0);
    EXPECT_EQ(block.lights[1].type, 1);
    EXPECT_EQ(block.lights[2].type, 2);
    EXPECT_EQ(block.lights[1].position, glm::vec3(1, 2, 3));
    EXPECT_EQ(block.lights[1].attenuation, glm::vec3(1.0f, 0.5f, 0.25f));
    const LightStd140& s = block.lights[2];
    EXPECT_EQ(s.direction, glm::vec3(0, 2, 0));
    EXPECT_EQ(s.sd, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(s.ss, glm::vec3(0.4f, 0.5f, 0.6f));
    EXPECT_EQ(s.sa, glm::vec3(0.7f, 0.8f, 0.9f));
    EXPECT_EQ(s.spotDirection, glm::vec3(0, 0, -3));
    EXPECT_EQ(s.cosInner, 0.95f);
    EXPECT_EQ(s.cosOuter, 0.75f);
    EXPECT_EQ(block.lights[3].type, 0) << "unused slots are zero";
    EXPECT_EQ(block.lights[3].sd, glm::vec3(0.0f));
}

TEST(LightBlock, MoreThanEightLightsIsABackendError) {
    std::vector<Light> lights(kMaxLights + 1);
    EXPECT_NO_THROW(makeLightBlock(std::span(lights).first(kMaxLights)));
    try {
        makeLightBlock(lights);
        FAIL() << "nine lights fitted";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::Backend);
    }
}

} // namespace
} // namespace phong::shading
