// Frame timing for `phong bench` (see bench_measure.hpp).
#include "cli/bench_measure.hpp"

#include "baseline/baseline_gles.hpp"
#include "cli/backend.hpp"
#include "cli/parse.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <sstream>

namespace phong::cli {

std::vector<std::string> splitBackends(const std::string& list) {
    std::vector<std::string> names;
    std::stringstream in(list);
    for (std::string name; std::getline(in, name, ',');) {
        parseChoice("--backends", name, {"baseline", "gl", "soft"});
        names.push_back(name);
    }
    if (names.empty()) throw usageError("--backends: expected a list of baseline,gl,soft");
    return names;
}

Renderer& BenchRenderers::get(const std::string& name) {
    std::unique_ptr<Renderer>& slot = renderers_[name];
    if (slot) return *slot;
    // llvmpipe reads it when its screen is made, so before the context exists.
    if (name != "soft") setenv("LP_NUM_THREADS", std::to_string(threads_).c_str(), 1);
    slot = name == "baseline" ? baseline::makeBaselineRenderer() : chooseBackend(name).renderer;
    return *slot;
}

std::optional<std::string> cannotDraw(const std::string& backend, const Scene& scene, const RenderOptions& options) {
    if (backend != "baseline") return std::nullopt;
    return baseline::cannotDraw(scene, options);
}

std::size_t triangleCount(const Scene& scene) {
    std::size_t n = 0;
    for (const Object& object : scene.objects) n += object.mesh->triangleCount();
    return n;
}

Timing measure(const std::string& name, Renderer& renderer, const Scene& scene, const RenderOptions& options,
               int warmup, int frames) {
    Timing t{name, "", options.width, options.height, options.threads, frames, triangleCount(scene)};
    // The baseline is timed as the minimal program is written: clear + draw + glReadPixels,
    // its rows left as GL reads them (they are flipped after the frames, for the comparison).
    auto* baseline = name == "baseline" ? dynamic_cast<baseline::Baseline*>(&renderer) : nullptr;
    auto frame = [&] { baseline ? baseline->frame(scene, options, t.last) : renderer.render(scene, options, t.last); };
    // Every frame renders into the same Image: no back end's time includes allocating (and
    // page-faulting) a new 8 MB picture.
    for (int i = 0; i < warmup; ++i) frame();
    std::vector<double> ms;
    for (int i = 0; i < frames; ++i) {
        auto start = std::chrono::steady_clock::now();
        frame();
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    if (baseline) baseline::flipRows(t.last);
    t.renderer = renderer.description(); // after the frames: soft names the threads it used
    t.stats = renderer.lastStats();
    std::sort(ms.begin(), ms.end());
    std::size_t n = ms.size();
    t.medianMs = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    t.minMs = ms.front();
    t.maxMs = ms.back();
    return t;
}

} // namespace phong::cli
