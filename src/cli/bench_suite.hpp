// The scenes of `phong bench --suite`: the kinds of scene users render, defined here in the
// repository so that every speed figure can be re-measured (DESIGN.md §7). Consumes a scene's
// name and the frame size; produces the Scene and RenderOptions to time.
#pragma once

#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <string>
#include <vector>

namespace phong::cli {

struct SuiteScene {
    std::string name; // "plane-magnified", ...
    std::string what; // one line: what the scene exercises
    Scene scene;
    RenderOptions options; // size and threads filled in by the caller's
};

// Every scene's name, in the order the suite runs them.
std::vector<std::string> suiteSceneNames();

// Builds scene `name` for a width × height frame (the grids' triangle sizes are in pixels of
// that frame). Throws usageError("--suite: ...") for an unknown name.
SuiteScene makeSuiteScene(const std::string& name, int width, int height);

} // namespace phong::cli
