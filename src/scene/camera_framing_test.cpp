// frameObjects: the model spans 90 % of the narrower side whatever camera options are given,
// the eye is outside it, near/far bracket it, and coordinates near float's limit frame.
#include "scene/assets.hpp"

#include <phong/error.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace phong {
namespace {

std::vector<Object> box(glm::vec3 lo, glm::vec3 hi) {
    auto mesh = std::make_shared<Mesh>();
    for (int i = 0; i < 8; ++i)
        mesh->positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
    mesh->normals.assign(8, glm::vec3(0, 1, 0));
    mesh->indices = {0, 1, 2};
    Object o;
    o.mesh = mesh;
    return {o};
}

// The largest |NDC x| and |NDC y| of the box's corners, and whether each is inside the depth range.
struct Extent {
    float x = 0, y = 0;
    bool depthInside = true;
};

Extent extent(const std::vector<Object>& objects, const Camera& c, float aspect) {
    glm::dmat4 m = glm::dmat4(c.projection(aspect)) * glm::dmat4(c.view());
    Extent e;
    for (const glm::vec3& p : objects[0].mesh->positions) {
        glm::dvec4 clip = m * glm::dvec4(glm::dvec3(p), 1.0);
        e.x = std::max(e.x, float(std::abs(clip.x / clip.w)));
        e.y = std::max(e.y, float(std::abs(clip.y / clip.w)));
        e.depthInside = e.depthInside && clip.w > 0 && std::abs(clip.z / clip.w) <= 1.0;
    }
    return e;
}

TEST(FrameObjects, FillsNinetyPercentOfTheNarrowerSideForEveryPartialRequest) {
    std::vector<Object> objects = box({-1, -2, -1}, {1, 2, 1});
    CameraRequest fovy, at, up, far;
    fovy.fovy = 30.0f;
    at.at = glm::vec3(0.5f, 0, 0);
    up.up = glm::vec3(0, 0, 1);
    far.far = 1000.0f;
    for (const CameraRequest& r : {CameraRequest{}, fovy, at, up, far}) {
        Camera c = frameObjects(objects, r, 4.0f / 3.0f);
        Extent e = extent(objects, c, 4.0f / 3.0f);
        EXPECT_NEAR(std::max(e.x, e.y), 0.9f, 1e-3f); // the tightest of the two sides is at 90 %
        EXPECT_LE(e.x, 0.9f + 1e-4f);
        EXPECT_TRUE(e.depthInside);
    }
}

TEST(FrameObjects, UpGivenTurnsTheEyeDirectionWithIt) {
    CameraRequest r;
    r.up = glm::vec3(0, 0, 1);
    Camera c = frameObjects(box({0, 0, 0}, {1, 1, 4}), r, 1.0f);
    glm::vec3 d = glm::normalize(c.eye - c.at);
    EXPECT_GT(d.z, 0.5f); // above, as (1,1,1) is above with +y up
    EXPECT_NEAR(d.z, 1.0f / std::sqrt(3.0f), 1e-4f);
}

TEST(FrameObjects, EyeGivenGetsNearAndFarFromTheModel) {
    CameraRequest r;
    r.eye = glm::vec3(0.03f);
    std::vector<Object> small = box(glm::vec3(-0.01f), glm::vec3(0.01f));
    Camera c = frameObjects(small, r, 1.0f);
    EXPECT_LT(c.near, 0.0347f); // the nearest corner is √3·0.02 away; not the chapter's 5, which clipped it all
    EXPECT_TRUE(extent(small, c, 1.0f).depthInside);
}

TEST(FrameObjects, CoordinatesNearFloatsLimitFrameWithoutOverflow) {
    std::vector<Object> huge = box(glm::vec3(-1e30f), glm::vec3(1e30f));
    Camera c = frameObjects(huge, {}, 1.0f);
    Extent e = extent(huge, c, 1.0f);
    EXPECT_NEAR(std::max(e.x, e.y), 0.9f, 1e-3f);
    EXPECT_TRUE(e.depthInside);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            EXPECT_TRUE(std::isfinite(c.view()[i][j]) && std::isfinite(c.projection(1.0f)[i][j]));
}

TEST(FrameObjects, ImpossibleRequestsNameTheFlag) {
    CameraRequest r;
    r.up = glm::vec3(0);
    EXPECT_THROW(frameObjects(box({0, 0, 0}, {1, 1, 1}), r, 1.0f), Error);
    r.up = glm::vec3(1, 1, 1);
    r.eye = glm::vec3(1.5f);
    r.at = glm::vec3(0.5f);
    try {
        frameObjects(box({0, 0, 0}, {1, 1, 1}), r, 1.0f);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), "--up: must not be parallel to the view direction (--at minus --eye)");
    }
}

TEST(FramedSun, ShinesFromAboveAndToTheRightOfTheEye) {
    Camera c;
    c.eye = glm::vec3(10);
    c.at = glm::vec3(0);
    glm::vec3 l = glm::normalize(framedSun(c).direction);
    // A box's three visible faces: n·l apart by more than 0.2.
    EXPECT_GT(l.y - l.x, 0.2f);
    EXPECT_GT(l.x - l.z, 0.2f);
    EXPECT_GT(l.z, 0.0f);
}

} // namespace
} // namespace phong
