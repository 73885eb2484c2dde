// Camera: consumes eye/at/up and the frustum of DESIGN §2; produces the chapter's viewMat
// (glm::lookAt) and projMat (glm::perspective). Impossible cameras are usage errors.
#include <phong/camera.hpp>
#include <phong/error.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <string>

namespace phong {

glm::mat4 Camera::view() const {
    const glm::vec3 forward = at - eye;
    if (glm::length(forward) == 0.0f) throw usageError("--eye, --at: the eye and the point looked at must differ");
    // lookAt builds its right axis from cross(forward, up); parallel vectors leave it zero.
    if (!(glm::length(up) > 0.0f)) throw usageError("--up: must not be zero");
    const glm::vec3 right = glm::cross(glm::normalize(forward), glm::normalize(up));
    if (!(glm::length(right) > 1e-6f)) throw usageError("--up: must not be parallel to the view direction");
    return glm::lookAt(eye, at, up);
}

glm::mat4 Camera::projection(float aspect) const {
    if (!(fovy > 0.0f && fovy < 180.0f)) throw usageError("--fovy: must be between 0 and 180 degrees");
    if (!(near > 0.0f)) throw usageError("--near: must be > 0");
    if (!(far > near)) throw usageError("--far: must be greater than --near");
    if (!(aspect > 0.0f) || !std::isfinite(aspect)) throw usageError("--size: the aspect ratio must be > 0");
    return glm::perspective(glm::radians(fovy), aspect, near, far);
}

} // namespace phong
