// Turning EGL and GL error codes into phong::backendError (exit 4): the names of the codes,
// and the check that follows each stage of a frame.
#pragma once

#include <EGL/egl.h>
#include <GLES3/gl3.h>

#include <string>

namespace phong::gl {

std::string eglErrorName(EGLint code); // "EGL_BAD_DISPLAY", or "EGL error 0x300c"
std::string glErrorName(GLenum code);  // "GL_INVALID_ENUM", or "GL error 0x500"

// Throws backendError("gl: STAGE: GL_INVALID_OPERATION") if glGetError reports anything;
// drains every pending error so that the next stage starts clean.
void checkGl(const std::string& stage);

} // namespace phong::gl
