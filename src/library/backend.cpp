// makeRenderer of include/phong/backend.hpp: a back end by name, `auto` decided by the EGL probe.
#include "gl/probe.hpp"

#include <phong/backend.hpp>
#include <phong/error.hpp>

namespace phong {

std::unique_ptr<Renderer> makeRenderer(const std::string& backend) {
    if (backend == "gl") return makeGlRenderer();
    if (backend == "soft") return makeSoftRenderer();
    if (backend != "auto") throw usageError("backend: expected auto|gl|soft, got '" + backend + "'");
    gl::Probe probe = gl::probe();
    return probe.available && probe.hardware ? makeGlRenderer() : makeSoftRenderer();
}

} // namespace phong
