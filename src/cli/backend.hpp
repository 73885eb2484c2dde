// Choosing a back end: `--backend auto|gl|soft`, and why (for --verbose and `doctor`).
#pragma once

#include <phong/renderer.hpp>

#include <memory>
#include <string>

namespace phong::cli {

struct BackendChoice {
    std::unique_ptr<Renderer> renderer;
    std::string why; // one line: what was chosen and the reason
};

// auto: gl when EGL gives a context on a hardware GPU; soft on llvmpipe/softpipe/SwiftShader
// (our CPU pipeline is faster than theirs) or when EGL is missing. Throws backendError (4)
// when `gl` is asked for and cannot be had.
BackendChoice chooseBackend(const std::string& name);

// The number of threads `0` stands for: every core.
int resolveThreads(int threads);

} // namespace phong::cli
