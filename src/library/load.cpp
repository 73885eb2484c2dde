// loadScene / builtinScene of include/phong/load.hpp: consumes a MESH spec or a scene file;
// produces the Scene `phong render SPEC` draws when no other option is given.
#include "scene/assets.hpp"
#include "scene/scene_file.hpp"
#include "shading/light_block.hpp"

#include <phong/error.hpp>
#include <phong/load.hpp>

namespace phong {

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

Scene sceneFromAsset(const std::string& spec, float aspect, const LoadOptions& load) {
    Scene scene;
    LoadedAsset asset = loadAsset(spec, load);
    scene.objects = std::move(asset.objects);
    const bool ownLights = !asset.lights.empty();
    if (ownLights) scene.lights = std::move(asset.lights);
    if (spec.rfind("builtin:", 0) != 0) { // framed and lit as `phong render MESH` does
        scene.camera = frameObjects(scene.objects, {}, aspect);
        if (!ownLights) scene.lights = {framedSun(scene.camera)};
    }
    return scene;
}

Scene sceneFromFile(const std::string& path, float aspect, const LoadOptions& load) {
    SceneFile file = loadSceneFile(path, load);
    if (!file.hasCamera) file.scene.camera = frameObjects(file.scene.objects, {}, aspect);
    return std::move(file.scene);
}

} // namespace

Scene loadScene(const std::string& spec, float aspect, bool allowAnyPath) {
    if (!(aspect > 0.0f) || aspect > 1e6f) throw usageError("aspect: expected width / height > 0");
    LoadOptions load{allowAnyPath};
    Scene scene = endsWith(spec, ".json") ? sceneFromFile(spec, aspect, load) : sceneFromAsset(spec, aspect, load);
    if (scene.lights.size() > std::size_t(shading::kMaxLights))
        throw inputError(spec, 0,
                         "the scene has " + std::to_string(scene.lights.size()) + " lights; at most " +
                             std::to_string(shading::kMaxLights));
    return scene;
}

Scene builtinScene(const std::string& name, int level) {
    if (name.find(':') != std::string::npos) throw usageError("builtin: unknown built-in '" + name + "'");
    if (level < 0) throw usageError("builtin: level must be > 0, got " + std::to_string(level));
    return loadScene("builtin:" + name + (level > 0 ? ":" + std::to_string(level) : ""));
}

} // namespace phong
