// Finding a helper program (ffmpeg, xvfb-run) the way a shell would: on PATH.
#pragma once

#include <string>

namespace phong::cli {

// The path of the executable `name` on PATH, or "".
std::string findProgram(const std::string& name);

} // namespace phong::cli
