// Camera: consumes eye/at/up and the frustum of DESIGN §2; produces the chapter's viewMat
// (glm::lookAt) and projMat (glm::perspective). Impossible cameras are usage errors.
#include <phong/camera.hpp>
#include <phong/error.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace phong {

namespace {

// v / its largest component, so that squaring it cannot overflow (a model at 1e30).
glm::vec3 scaledDown(glm::vec3 v) {
    float m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    return m > 0.0f ? v / m : v;
}

// glm::lookAt for an eye and at whose difference squares past float's range: the same
// matrix (glm's lookAtRH layout), with the axes made from scaled-down vectors.
glm::mat4 lookAtFar(glm::vec3 eye, glm::vec3 forward, glm::vec3 up) {
    const glm::vec3 f = glm::normalize(scaledDown(forward));
    const glm::vec3 s = glm::normalize(glm::cross(f, scaledDown(up)));
    const glm::vec3 u = glm::cross(s, f);
    glm::mat4 m(1.0f);
    for (int i = 0; i < 3; ++i) {
        m[i][0] = s[i];
        m[i][1] = u[i];
        m[i][2] = -f[i];
    }
    m[3][0] = -glm::dot(s, eye);
    m[3][1] = -glm::dot(u, eye);
    m[3][2] = glm::dot(f, eye);
    return m;
}

} // namespace

glm::mat4 Camera::view() const {
    const glm::vec3 forward = at - eye;
    if (glm::length(scaledDown(forward)) == 0.0f)
        throw usageError("--eye, --at: the eye and the point looked at must differ");
    // lookAt builds its right axis from cross(forward, up); parallel vectors leave it zero.
    if (!(glm::length(scaledDown(up)) > 0.0f)) throw usageError("--up: must not be zero");
    const glm::vec3 right = glm::cross(glm::normalize(scaledDown(forward)), glm::normalize(scaledDown(up)));
    if (!(glm::length(right) > 1e-6f)) throw usageError("--up: must not be parallel to the view direction");
    if (!std::isfinite(glm::length(forward)) || !std::isfinite(glm::length(up))) return lookAtFar(eye, forward, up);
    return glm::lookAt(eye, at, up);
}

glm::mat4 Camera::projection(float aspect) const {
    if (!(fovy > 0.0f && fovy < 180.0f)) throw usageError("--fovy: must be between 0 and 180 degrees");
    if (!(near > 0.0f)) throw usageError("--near: must be > 0");
    if (!(far > near)) throw usageError("--far: must be greater than --near");
    if (!(aspect > 0.0f) || !std::isfinite(aspect)) throw usageError("--size: the aspect ratio must be > 0");
    // glm computes 2·far·near in float, which overflows for a model near float's limit: then
    // the same matrix in double, rounded once.
    if (!std::isfinite(2.0f * far * near))
        return glm::mat4(glm::perspective(glm::radians(double(fovy)), double(aspect), double(near), double(far)));
    return glm::perspective(glm::radians(fovy), aspect, near, far);
}

} // namespace phong
