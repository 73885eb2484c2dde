// Test support: the scenes the end-to-end tests render, built through the public API, and
// one renderer of each back end per test process (making an EGL context costs time).
#pragma once

#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <string>

namespace phong::testing {

// The chapter's scene: the teapot with the brick texture, the sun, the sample's camera.
Scene chapterScene();
// `builtin:NAME` with the brick texture and the chapter's camera and light.
Scene builtinScene(const std::string& name);
// A mesh file loaded as the CLI loads it (framed automatically).
Scene fileScene(const std::string& path, float aspect);

Renderer& glRenderer();
Renderer& softRenderer();

// A 2^k × 2^k RGBA8 texture of four flat-coloured quadrants: red, green / blue, white.
std::shared_ptr<const Texture> quadrantTexture(int size);

} // namespace phong::testing
