// Choosing a back end by name, as `--backend auto|gl|soft` does (DESIGN.md §3).
#pragma once

#include <phong/renderer.hpp>

#include <memory>
#include <string>

namespace phong {

// "gl", "soft", or "auto": gl when EGL gives a context on a hardware GPU, soft on a software
// rasterizer (llvmpipe, softpipe, SwiftShader: the CPU pipeline is faster) or without EGL.
// Throws usageError for another name and backendError when "gl" cannot be had.
std::unique_ptr<Renderer> makeRenderer(const std::string& backend);

} // namespace phong
