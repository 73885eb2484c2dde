// The gl back end's EGL platform, in the browser: there is none — the page's WebGL 2
// context, made by Emscripten's GLFW, is current, and the viewer builds its GlRenderer
// InCurrentContext. These definitions stand in for src/gl/egl_platform.cpp (whose Mesa
// surfaceless and device displays em++ has no headers for) so that gl_renderer.cpp links.
#include "gl/egl_platform.hpp"

namespace phong::gl {

EglPlatform::EglPlatform() { throw backendError("EGL: not available in the browser (the page's WebGL 2 context is used)"); }
EglPlatform::~EglPlatform() = default;
void EglPlatform::makeCurrent() {}
void EglPlatform::release() {}

} // namespace phong::gl
