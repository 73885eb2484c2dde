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
        // The world-space box of the object's box: its 8 corners through the world matrix
        // (glTF nodes and scene files place objects; OBJ and built-ins have identity).
        Bounds b = bounds(*object.mesh);
        for (int corner = 0; corner < 8; ++corner) {
            glm::vec3 p{corner & 1 ? b.max.x : b.min.x, corner & 2 ? b.max.y : b.min.y, corner & 4 ? b.max.z : b.min.z};
            p = glm::vec3(object.world * glm::vec4(p, 1.0f));
            box.min = first ? p : glm::min(box.min, p);
            box.max = first ? p : glm::max(box.max, p);
            first = false;
        }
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
