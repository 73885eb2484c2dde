// JSON scene files (`phong render --scene FILE`). Consumes a scene file (docs/scene.schema.json
// describes exactly what is accepted) and the meshes and textures it names; produces the
// Scene, plus what the command line needs to know to let its options override the file.
#pragma once

#include "scene/assets.hpp"

#include <phong/scene.hpp>

#include <glm/glm.hpp>

#include <optional>
#include <string>

namespace phong {

class AssetCache;

// The render options a scene file may give (issue 17); unset where it gives none.
struct SceneFileQuality {
    std::optional<int> msaa;       // "msaa": 1 | 4
    std::optional<bool> shadows;   // "shadows": every directional and spot light casts
    std::optional<int> shadowSize; // "shadowSize": 16 .. 8192
};

struct SceneFile {
    Scene scene;
    SceneFileQuality quality;
    std::optional<glm::ivec2> size; // "size": "WxH"
    // Which top-level parts the file gave. A part not given holds phong's default (the
    // chapter's camera, the sun, the default background): the CLI may override or frame it.
    bool hasCamera = false;
    bool hasLights = false; // "lights" given (glTF lights of the objects are added either way)
    bool hasBackground = false;
};

// Reads and validates a scene file: unknown keys and wrong types are errors naming the JSON
// pointer (`FILE: /objects/2/material/shininess: expected a number > 0`, exit 3). Mesh and
// texture paths are relative to the scene file's folder.
SceneFile loadSceneFile(const std::string& path, const LoadOptions& options = {});
// The same with meshes and textures from `assets` (a batch worker's cache, or a validating
// one that loads none of them: scene_document.hpp).
SceneFile readSceneFile(const std::string& path, AssetCache& assets);

// Only the file's "size", for the image size when --size is not given (no meshes are read).
std::optional<glm::ivec2> sceneFileSize(const std::string& path);
// Only the file's "msaa", "shadows" and "shadowSize" (no meshes are read).
SceneFileQuality sceneFileQuality(const std::string& path);

} // namespace phong
