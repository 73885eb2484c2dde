// Choosing a back end: `--backend auto|gl|soft`, and why (for --verbose and `doctor`).
#pragma once

#include "gl/probe.hpp"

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

// What `auto` picks for this probe ("gl" or "soft") and the one-line why, without making a
// renderer: chooseBackend's reasoning, shared with `phong doctor`.
struct AutoChoice {
    std::string backend;
    std::string why;
};
AutoChoice explainAutoChoice(const gl::Probe& probe);

// Which back end `name` (auto|gl|soft) means here, and why: auto follows explainAutoChoice
// on this machine's probe. chooseBackend and `phong view` both decide through it.
AutoChoice decideBackend(const std::string& name);

// The number of threads `0` stands for: every core.
int resolveThreads(int threads);

} // namespace phong::cli
