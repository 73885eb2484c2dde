// glTF cameras (see gltf_cameras.hpp). `aspectRatio` is ignored: the image's size decides it,
// as it does for every other camera phong draws with.
#include "scene/gltf_cameras.hpp"

#include <glm/gtc/constants.hpp>

namespace phong::gltf {

std::optional<CameraRequest> readCamera(GltfDocument& doc, std::size_t index, const glm::mat4& world) {
    json::Value camera = doc.item("cameras", index).expectObject();
    std::string type = camera.get("type").string();
    if (type == "orthographic") return std::nullopt;
    if (type != "perspective") throw camera.get("type").error("expected perspective or orthographic");
    json::Value p = camera.get("perspective").expectObject();
    CameraRequest r;
    r.fovy = float(glm::degrees(p.get("yfov").inRange(1e-6, glm::pi<double>() - 1e-6)));
    double near = p.get("znear").number();
    if (!(near > 0.0)) throw p.get("znear").error("expected a number > 0");
    r.near = float(near);
    if (std::optional<json::Value> far = p.find("zfar")) {
        if (!(far->number() > near)) throw far->error("expected a number > znear");
        r.far = float(far->number());
    }
    glm::vec3 eye(world[3]);
    glm::vec3 forward = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f);
    glm::vec3 up = glm::mat3(world) * glm::vec3(0.0f, 1.0f, 0.0f);
    if (!(glm::length(forward) > 0.0f) || !(glm::length(glm::cross(forward, up)) > 0.0f))
        throw doc.error("/cameras/" + std::to_string(index) + ": the node that places it has a degenerate matrix");
    r.eye = eye;
    r.at = eye + glm::normalize(forward);
    r.up = glm::normalize(up);
    return r;
}

} // namespace phong::gltf
