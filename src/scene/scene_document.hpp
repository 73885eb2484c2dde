// The parts of a scene file, for documents that embed them: a batch job line is a scene file's
// keys (or a mesh or scene path plus some of them) with render options beside. Consumes JSON
// values that know their pointer; produces the scene's parts, with the same checks and the
// same `FILE: /pointer: what` messages (exit 3) as a scene file (scene_file.cpp).
#pragma once

#include "scene/asset_cache.hpp"
#include "scene/json_value.hpp"
#include "scene/scene_file.hpp"

#include <phong/scene.hpp>

#include <string>
#include <vector>

namespace phong::scene_document {

glm::ivec2 sizeOf(const json::Value& v);                 // "WxH"
glm::vec4 backgroundOf(const json::Value& v);            // [R, G, B(, A)]
Camera cameraOf(const json::Value& v, Camera base = {}); // the keys given, laid over `base`
std::vector<Light> lightsOf(const json::Value& v);       // the "lights" array
// The "material" keys given, laid over `m`; textures relative to `folder`, through `assets`.
void applyMaterial(const json::Value& v, Material& m, const std::string& folder, AssetCache& assets);
// The asset a "mesh" value names (relative to `folder` unless `builtin:`); its errors are
// reported at the value's pointer.
std::shared_ptr<const LoadedAsset> meshOf(const json::Value& v, const std::string& folder, AssetCache& assets);

// Every scene key of `root` ("size", "background", "camera", "lights", "objects"; the caller
// checks that no other key is there), meshes and textures relative to `folder`.
SceneFile readSceneRoot(const json::Value& root, const std::string& folder, AssetCache& assets);

} // namespace phong::scene_document
