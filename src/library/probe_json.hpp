// The pixel probe (soft/probe.hpp) as one JSON object: the fields of `phong probe --json`,
// shared by the CLI and include/phong/aov.hpp's probeJson (so Python's phong.probe has them too).
#pragma once

#include "soft/probe.hpp"

#include <nlohmann/json.hpp>

namespace phong {

// Background pixels carry x, y, covered, shading, specular_model, rgba8; covered ones add the
// triangle, interpolants and material, and, where the shading is lit, n, v and each light's terms.
nlohmann::json probeToJson(const soft::PixelProbe& p);

// "fragment", "vertex", "none", "flat".
const char* shadingName(Shading s);

} // namespace phong
