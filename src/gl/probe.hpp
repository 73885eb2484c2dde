// What the gl back end can get on this machine, without rendering anything.
#pragma once

#include <string>
#include <vector>

namespace phong::gl {

struct Probe {
    bool available = false;  // an OpenGL ES 3.0 context could be made
    bool hardware = false;   // its GL_RENDERER is not llvmpipe / softpipe / SwiftShader
    std::string renderer;    // GL_RENDERER, GL_VERSION
    std::vector<std::string> attempts; // "surfaceless: ok", "device 0: EGL_BAD_ALLOC", ...
};

Probe probe();

} // namespace phong::gl
