// From shaders/ to the sources one program compiles: consumes a shader file's name and a
// shading mode (and, for a per-term image, the term's name); produces GLSL ES 3.00 text with
// the mode's #define (and PHONG_AOV, PHONG_AOV_<TERM>) after the #version line and every
// `#include "X.glsl"` line replaced by shaders/X.glsl.
#pragma once

#include <phong/renderer.hpp>

#include <string>
#include <string_view>

namespace phong::gl {

// "PHONG_SHADING_FRAGMENT", "PHONG_SHADING_VERTEX", "PHONG_SHADING_NONE", "PHONG_SHADING_FLAT".
std::string_view shadingDefine(Shading shading);

// "diffuse" → "PHONG_AOV_DIFFUSE": the define that selects a per-term image (src/soft/aov.hpp's
// names) in phong.frag.
std::string aovDefine(std::string_view aov);

// The complete source of `file` ("phong.vert" / "phong.frag") for `shading`, writing the term
// `aov` instead of the colour when it is not empty. Throws backendError if a file is not
// embedded or has no #version line.
std::string shaderVariant(std::string_view file, Shading shading, std::string_view aov = {});

} // namespace phong::gl
