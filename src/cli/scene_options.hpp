// The options `render`, `bench` (and later `view`, `compare`) share: everything that says
// what to draw and how, as text from the command line, turned into a Scene + RenderOptions.
#pragma once

#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace phong::cli {

struct SceneOptions {
    std::string mesh = "builtin:teapot";
    std::string size = "800x600";
    std::string backend = "auto";
    std::optional<std::string> eye, at, up, fovy, near, far;
    std::optional<std::string> lightDir, lightDiffuse, lightSpecular, lightAmbient;
    std::optional<std::string> texture;
    std::optional<std::string> matDiffuse, matSpecular, matAmbient, matEmissive, shininess;
    std::string shading = "fragment";
    std::string cull = "none";
    bool twoSided = false;
    std::string background = "0.1,0.1,0.1,1";
    int threads = 0;
    bool verbose = false;
};

// Registers every option of DESIGN.md §3 on `app`, storing into `options`.
void addSceneOptions(CLI::App& app, SceneOptions& options);

// Validates the options (usageError, exit 2), loads the mesh and texture (inputError, exit 3)
// and builds the scene: the chapter's camera, light and material unless overridden.
Scene buildScene(const SceneOptions& options);
RenderOptions buildRenderOptions(const SceneOptions& options);

} // namespace phong::cli
