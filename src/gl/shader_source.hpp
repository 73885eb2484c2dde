// The GLSL files of shaders/, embedded at build time by cmake/embed_shaders.cmake.
#pragma once

#include <string_view>

namespace phong::gl {

// The text of shaders/NAME ("phong.frag"), or empty if there is no such file.
std::string_view shaderSource(std::string_view name);

} // namespace phong::gl
