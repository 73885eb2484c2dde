// The viewer's camera controls (see orbit.hpp). Rotations keep `up` perpendicular to the
// view direction, so glm::lookAt never sees the two parallel (a usage error in DESIGN.md §2).
#include "viewer/orbit.hpp"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace phong::viewer {
namespace {

// The point of the unit arcball under p; outside the ball, the nearest point of its rim.
glm::vec3 ballPoint(glm::vec2 p) {
    float d2 = glm::dot(p, p);
    if (d2 > 1.0f) return glm::vec3(p / std::sqrt(d2), 0.0f);
    return glm::vec3(p, std::sqrt(1.0f - d2));
}

struct Frame {
    glm::vec3 right, up, back; // camera axes in world space (back = from at towards eye)
};

Frame cameraFrame(const Camera& c) {
    glm::vec3 back = glm::normalize(c.eye - c.at);
    glm::vec3 right = glm::normalize(glm::cross(c.up, back));
    return {right, glm::cross(back, right), back};
}

void rotateAboutAt(Camera& c, const glm::quat& q) {
    c.eye = c.at + q * (c.eye - c.at);
    c.up = glm::normalize(q * c.up);
}

} // namespace

void arcball(Camera& camera, glm::vec2 p0, glm::vec2 p1) {
    glm::vec3 a = ballPoint(p0), b = ballPoint(p1);
    glm::vec3 axis = glm::cross(a, b);
    if (glm::length(axis) < 1e-6f) return;
    float angle = std::acos(std::clamp(glm::dot(a, b), -1.0f, 1.0f));
    Frame f = cameraFrame(camera);
    glm::vec3 worldAxis = glm::normalize(axis.x * f.right + axis.y * f.up + axis.z * f.back);
    // The scene turns by +angle, so the camera turns by −angle about the same axis.
    rotateAboutAt(camera, glm::angleAxis(-angle, worldAxis));
}

void dolly(Camera& camera, float steps) {
    glm::vec3 offset = camera.eye - camera.at;
    // Never past the near plane's distance, and, zooming out, never so far that what sits
    // about `at` nears the far plane (unless the camera already was that far).
    float farthest = std::max(glm::length(offset), camera.far * 0.5f);
    float distance = std::clamp(glm::length(offset) * std::pow(0.9f, steps), camera.near * 1.5f, farthest);
    camera.eye = camera.at + glm::normalize(offset) * distance;
}

void pan(Camera& camera, glm::vec2 p0, glm::vec2 p1, float aspect) {
    Frame f = cameraFrame(camera);
    // Half the view's height at the distance of `at` spans one unit of pointer movement.
    float halfHeight = glm::length(camera.eye - camera.at) * std::tan(glm::radians(camera.fovy) * 0.5f);
    glm::vec2 d = (p1 - p0) * halfHeight;
    glm::vec3 shift = -(d.x * aspect) * f.right - d.y * f.up;
    camera.eye += shift;
    camera.at += shift;
}

void spin(Camera& camera, float seconds) {
    glm::vec3 axis = glm::normalize(camera.up);
    glm::quat q = glm::angleAxis(glm::radians(kSpinDegreesPerSecond * seconds), axis);
    camera.eye = camera.at + q * (camera.eye - camera.at);
}

} // namespace phong::viewer
