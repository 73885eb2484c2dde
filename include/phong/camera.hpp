// Camera: glm::lookAt + glm::perspective with the chapter's sample defaults.
#pragma once

#include <glm/glm.hpp>

namespace phong {

struct Camera {
    glm::vec3 eye{30.0f, 30.0f, 30.0f};
    glm::vec3 at{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovy = 60.0f;  // vertical field of view, degrees
    float near = 5.0f;
    float far = 300.0f;

    glm::mat4 view() const;                     // viewMat
    glm::mat4 projection(float aspect) const;   // projMat, aspect = width / height
};

} // namespace phong
