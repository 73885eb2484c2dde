// Shadow cameras (see shadow_frustum.hpp): glm's lookAt, ortho and perspective, as the main
// camera's, so both back ends take the same float matrices.
#include "scene/shadow_frustum.hpp"

#include <phong/error.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace phong::shadow {

void checkQualityOptions(const RenderOptions& options) {
    if (options.msaa != 1 && options.msaa != 4)
        throw usageError("--msaa: expected 1 or 4, got " + std::to_string(options.msaa));
    if (options.shadowSize < kMinSize || options.shadowSize > kMaxSize)
        throw usageError("--shadow-size: expected " + std::to_string(kMinSize) + " to " + std::to_string(kMaxSize) +
                         ", got " + std::to_string(options.shadowSize));
}

bool casts(const Light& light, const RenderOptions& options) {
    if (light.type == LightType::Point) return false;
    return options.shadows || light.castsShadow;
}

bool anyCasts(const Scene& scene, const RenderOptions& options) {
    return std::any_of(scene.lights.begin(), scene.lights.end(), [&](const Light& l) { return casts(l, options); });
}

namespace {

// An up vector not parallel to `forward`.
glm::vec3 upFor(glm::vec3 forward) {
    return std::abs(forward.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
}

glm::vec3 corner(const Bounds& box, int i) {
    return {i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z};
}

// (0.5, 0.5, 0.5) scale and offset: clip [-1, 1] → texture [0, 1].
glm::mat4 biasMatrix() {
    glm::mat4 b(0.5f);
    b[3] = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    return b;
}

// Orthographic, looking along −l, its box the light-space extent of the scene's 8 corners
// (1 % margin, so that no surface lies exactly on the map's edge or its far plane).
LightCamera directional(const Light& light, const Bounds& box) {
    glm::vec3 l = glm::normalize(light.direction);
    glm::vec3 c = box.centre();
    float r = std::max(glm::length(box.max - box.min) * 0.5f, 1e-3f);
    LightCamera cam;
    cam.view = glm::lookAt(c + l * (2.0f * r), c, upFor(l));
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (int i = 0; i < 8; ++i) {
        glm::vec3 p = glm::vec3(cam.view * glm::vec4(corner(box, i), 1.0f));
        lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    glm::vec3 margin = (hi - lo) * 0.01f + glm::vec3(1e-3f);
    lo -= margin, hi += margin;
    cam.proj = glm::ortho(lo.x, hi.x, lo.y, hi.y, -hi.z, -lo.z);
    return cam;
}

// Perspective from the spot's position along spotDirection, its field of view the outer cone
// (5 % wider, at most 170°), near and far around the scene's corners in front of the light.
LightCamera spot(const Light& light, const Bounds& box) {
    glm::vec3 d = glm::normalize(light.spotDirection);
    float fovy = std::min(2.0f * std::acos(std::clamp(light.cosOuter, -1.0f, 1.0f)) * 1.05f, glm::radians(170.0f));
    float nearest = 1e30f, farthest = -1e30f;
    for (int i = 0; i < 8; ++i) {
        float depth = glm::dot(corner(box, i) - light.position, d);
        nearest = std::min(nearest, depth), farthest = std::max(farthest, depth);
    }
    float far = farthest > 0.0f ? farthest * 1.01f : 1.0f;
    float near = std::max(nearest * 0.99f, far * 1e-3f);
    LightCamera cam;
    cam.view = glm::lookAt(light.position, light.position + d, upFor(d));
    cam.proj = glm::perspective(fovy, 1.0f, near, far);
    return cam;
}

} // namespace

LightCamera lightCamera(const Light& light, const Bounds& box) {
    LightCamera cam = light.type == LightType::Spot ? spot(light, box) : directional(light, box);
    cam.shadowMat = biasMatrix() * cam.proj * cam.view;
    return cam;
}

} // namespace phong::shadow
