// Automatic framing (DESIGN.md §3): the camera for a loaded mesh given no camera options.
//
// Consumes: the objects' bounding box, the vertical field of view and the image's aspect.
// Produces: a Camera looking at the box's centre from along (1,1,1), near and far around it.
#include "scene/assets.hpp"

#include <algorithm>
#include <cmath>

namespace phong {

Bounds bounds(const std::vector<Object>& objects) {
    Bounds box;
    bool first = true;
    for (const Object& object : objects) {
        if (!object.mesh || object.mesh->positions.empty()) continue;
        Bounds b = bounds(*object.mesh);
        box.min = first ? b.min : glm::min(box.min, b.min);
        box.max = first ? b.max : glm::max(box.max, b.max);
        first = false;
    }
    return box;
}

Camera frameBounds(const Bounds& box, float fovyDegrees, float aspect) {
    Camera c;
    c.fovy = fovyDegrees;
    float radius = std::max(glm::length(box.max - box.min) * 0.5f, 1e-3f);
    // The bounding sphere must fit the narrower of the two fields of view, with a 10% margin.
    float halfFov = glm::radians(fovyDegrees) * 0.5f;
    float narrowHalf = aspect < 1.0f ? std::atan(std::tan(halfFov) * aspect) : halfFov;
    float distance = 1.1f * radius / std::sin(narrowHalf);
    c.at = box.centre();
    c.eye = c.at + glm::normalize(glm::vec3(1.0f)) * distance;
    c.near = std::max(distance - 1.5f * radius, distance * 0.01f);
    c.far = distance + 1.5f * radius;
    return c;
}

} // namespace phong
