// glTF cameras → CameraRequests. Consumes `cameras[i]` and the world matrix of a node that
// uses it; produces what `--camera N` frames with: eye at the node's origin, looking down its
// −Z with its +Y up, yfov, znear and zfar (when given; otherwise framing derives far).
#pragma once

#include "scene/assets.hpp"
#include "scene/gltf_document.hpp"

#include <optional>

namespace phong::gltf {

// nullopt for an orthographic camera (phong's camera is perspective).
std::optional<CameraRequest> readCamera(GltfDocument& doc, std::size_t index, const glm::mat4& world);

} // namespace phong::gltf
