// The options `render`, `bench` (and later `view`, `compare`) share: everything that says
// what to draw and how, as text from the command line, turned into a Scene + RenderOptions.
#pragma once

#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace phong::cli {

struct SceneOptions {
    std::string mesh = "builtin:teapot";
    bool meshGiven = false;           // MESH typed: with --scene it is a usage error
    std::optional<std::string> scene; // --scene FILE.json: what it gives, options given override
    bool allowAnyPath = false;        // glTF: buffers and images outside the asset's folder
    bool strict = false;              // --strict: a loader's warnings are errors (exit 3)
    std::string size = "800x600";
    bool sizeGiven = false;           // --size given: it overrides the scene file's size
    std::string backend = "auto";
    std::optional<std::string> eye, at, up, fovy, near, far;
    std::optional<int> camera; // --camera N: the glTF file's cameras[N]
    std::optional<std::string> lightDir, lightDiffuse, lightSpecular, lightAmbient;
    std::vector<std::string> lights; // --light, repeatable: light_spec.hpp's grammar
    std::optional<std::string> texture;
    std::optional<std::string> matDiffuse, matSpecular, matAmbient, matEmissive, shininess;
    std::string shading = "fragment";
    std::string specular = "phong";
    std::string cull = "none";
    bool twoSided = false;
    std::string background = "0.1,0.1,0.1,1";
    bool backgroundGiven = false;
    int threads = 0;
    bool verbose = false;
    // Issue 17: image quality (the scene file's "msaa", "shadows", "shadowSize" unless given).
    std::optional<std::string> msaa, shadowSize;
    bool shadows = false;
};

// Registers every option of DESIGN.md §3 on `app`, storing into `options`.
void addSceneOptions(CLI::App& app, SceneOptions& options);

// Validates the options (usageError, exit 2), loads the mesh or the --scene file and the
// texture (inputError, exit 3) and builds the scene: the chapter's camera, light and material
// unless overridden (a scene file's camera, lights and background are overridden only by the
// options that are given; material options apply to every object). The
// lights: the sun alone unless --light is given; then the --light lights, after the sun of
// the --light-dir/-diffuse/-specular/-ambient flags if any of those is given too.
Scene buildScene(const SceneOptions& options);
RenderOptions buildRenderOptions(const SceneOptions& options);
// The scene's lights alone, as buildScene makes them (usageError for a bad --light).
std::vector<Light> buildLights(const SceneOptions& options);

} // namespace phong::cli
