// Camera: the chapter's viewMat and projMat are GLM's, and the frustum maps as OpenGL says.
#include <phong/camera.hpp>
#include <phong/error.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace phong {
namespace {

glm::vec3 toNdc(const Camera& camera, float aspect, glm::vec3 world) {
    const glm::vec4 clip = camera.projection(aspect) * camera.view() * glm::vec4(world, 1.0f);
    return glm::vec3(clip) / clip.w;
}

Camera tilted() {
    Camera c;
    c.eye = {-4.0f, 12.0f, 25.0f};
    c.at = {1.0f, 2.0f, -3.0f};
    c.up = {0.1f, 1.0f, 0.0f};
    c.fovy = 45.0f;
    c.near = 2.0f;
    c.far = 80.0f;
    return c;
}

TEST(Camera, ViewIsGlmLookAt) {
    for (const Camera& c : {Camera{}, tilted()}) EXPECT_EQ(c.view(), glm::lookAt(c.eye, c.at, c.up));
}

// Up to float rounding: the compiler may fold tan() of a constant here but not in camera.cpp.
void expectNearMatrix(const glm::mat4& actual, const glm::mat4& expected) {
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            EXPECT_NEAR(actual[col][row], expected[col][row], 1e-6f * std::max(1.0f, std::abs(expected[col][row])))
                << "[" << col << "][" << row << "]";
}

TEST(Camera, ProjectionIsGlmPerspectiveOfTheVerticalFovInDegrees) {
    for (const Camera& c : {Camera{}, tilted()})
        expectNearMatrix(c.projection(800.0f / 600.0f),
                         glm::perspective(glm::radians(c.fovy), 800.0f / 600.0f, c.near, c.far));
}

TEST(Camera, DefaultsAreTheChaptersSample) {
    const Camera c;
    EXPECT_EQ(c.eye, glm::vec3(30.0f));
    EXPECT_EQ(c.at, glm::vec3(0.0f));
    EXPECT_EQ(c.up, glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(c.fovy, 60.0f);
    EXPECT_EQ(c.near, 5.0f);
    EXPECT_EQ(c.far, 300.0f);
}

TEST(Camera, AtPointProjectsToTheNdcCentre) {
    for (const Camera& c : {Camera{}, tilted()}) {
        const glm::vec3 ndc = toNdc(c, 4.0f / 3.0f, c.at);
        EXPECT_NEAR(ndc.x, 0.0f, 1e-6f);
        EXPECT_NEAR(ndc.y, 0.0f, 1e-6f);
    }
}

TEST(Camera, NearPlaneMapsToDepthMinusOneAndFarPlaneToPlusOne) {
    for (const Camera& c : {Camera{}, tilted()}) {
        const glm::vec3 axis = glm::normalize(c.at - c.eye);
        // float32 depth: 1e-4 is a few ULPs of the far/near ratio's amplification.
        EXPECT_NEAR(toNdc(c, 1.5f, c.eye + c.near * axis).z, -1.0f, 1e-4f);
        EXPECT_NEAR(toNdc(c, 1.5f, c.eye + c.far * axis).z, 1.0f, 1e-4f);
        EXPECT_NEAR(toNdc(c, 1.5f, c.eye + 0.5f * (c.near + c.far) * axis).x, 0.0f, 1e-5f);
    }
}

TEST(Camera, TopOfTheFieldOfViewMapsToNdcYOne) {
    Camera c; // fovy 60: a point at angle 30° above the axis is on the top plane
    const glm::vec3 axis = glm::normalize(c.at - c.eye);
    const glm::vec3 right = glm::normalize(glm::cross(axis, c.up));
    const glm::vec3 up = glm::cross(right, axis);
    const glm::vec3 p = c.eye + 50.0f * axis + 50.0f * std::tan(glm::radians(30.0f)) * up;
    EXPECT_NEAR(toNdc(c, 2.0f, p).y, 1.0f, 1e-5f);
}

void expectUsageError(auto&& call) {
    try {
        call();
        ADD_FAILURE() << "no phong::Error thrown";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::Usage) << e.what();
    }
}

TEST(Camera, UpParallelToTheViewDirectionIsAUsageError) {
    Camera c;
    c.up = {2.0f, 2.0f, 2.0f}; // along eye − at
    expectUsageError([&] { (void)c.view(); });
    c.up = glm::vec3(0.0f);
    expectUsageError([&] { (void)c.view(); });
    c = Camera{};
    c.at = c.eye;
    expectUsageError([&] { (void)c.view(); });
}

TEST(Camera, ImpossibleFrustumIsAUsageError) {
    Camera c;
    c.near = 0.0f;
    expectUsageError([&] { (void)c.projection(1.0f); });
    c = Camera{};
    c.far = c.near;
    expectUsageError([&] { (void)c.projection(1.0f); });
    c = Camera{};
    c.fovy = 180.0f;
    expectUsageError([&] { (void)c.projection(1.0f); });
    expectUsageError([&] { (void)Camera{}.projection(0.0f); });
}

} // namespace
} // namespace phong
