// From shaders/ to the sources one program compiles: consumes a shader file's name and a
// shading mode; produces GLSL ES 3.00 text with the mode's #define after the #version line
// and every `#include "X.glsl"` line replaced by shaders/X.glsl.
#pragma once

#include <phong/renderer.hpp>

#include <string>
#include <string_view>

namespace phong::gl {

// "PHONG_SHADING_FRAGMENT", "PHONG_SHADING_VERTEX", "PHONG_SHADING_NONE", "PHONG_SHADING_FLAT".
std::string_view shadingDefine(Shading shading);

// The complete source of `file` ("phong.vert" / "phong.frag") for `shading`. Throws
// backendError if a file is not embedded or has no #version line.
std::string shaderVariant(std::string_view file, Shading shading);

} // namespace phong::gl
