#include "cli/backend.hpp"

#include "gl/probe.hpp"

#include <thread>

namespace phong::cli {

int resolveThreads(int threads) {
    if (threads > 0) return threads;
    unsigned cores = std::thread::hardware_concurrency();
    return cores > 0 ? int(cores) : 1;
}

AutoChoice explainAutoChoice(const gl::Probe& probe) {
    if (probe.available && probe.hardware) return {"gl", "gl: auto chose the hardware GPU (" + probe.renderer + ")"};
    if (probe.available)
        return {"soft", "soft: auto chose the CPU pipeline because gl is a software rasterizer (" + probe.renderer + ")"};
    std::string attempts;
    for (const std::string& a : probe.attempts) attempts += (attempts.empty() ? "" : "; ") + a;
    return {"soft", "soft: auto chose the CPU pipeline because EGL gave no context (" + attempts + ")"};
}

AutoChoice decideBackend(const std::string& name) {
    if (name == "gl" || name == "soft") return {name, name + ": asked for with --backend " + name};
    return explainAutoChoice(gl::probe());
}

BackendChoice chooseBackend(const std::string& name) {
    AutoChoice choice = decideBackend(name);
    return {choice.backend == "gl" ? makeGlRenderer() : makeSoftRenderer(), choice.why};
}

} // namespace phong::cli
