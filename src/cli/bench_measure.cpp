// Frame timing for `phong bench` (see bench_measure.hpp).
#include "cli/bench_measure.hpp"

#include "baseline/baseline_gles.hpp"
#include "cli/backend.hpp"
#include "cli/parse.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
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

std::string describeStages(const StageTimes& s) {
    char text[128];
    std::snprintf(text, sizeof text, "vertex %.2f, geometry %.2f, shadows %.2f, tiles %.2f (median ms of each pass)",
                  s.vertexMs, s.geometryMs, s.shadowMs, s.tileMs);
    return text;
}

nlohmann::json jsonOf(const Timing& t) {
    nlohmann::json row = {{"backend", t.backend},     {"renderer", t.renderer}, {"width", t.width},
                          {"height", t.height},       {"triangles", t.triangles}, {"threads", t.threads},
                          {"frames", t.frames},       {"median_ms", t.medianMs}, {"min_ms", t.minMs},
                          {"max_ms", t.maxMs},        {"msaa", t.msaa}};
    if (t.backend == "soft")
        row["stages_ms"] = {{"vertex", t.stages.vertexMs},
                            {"geometry", t.stages.geometryMs},
                            {"shadows", t.stages.shadowMs},
                            {"tiles", t.stages.tileMs}};
    return row;
}

namespace {

// One frame of `c` into its Timing's Image. The baseline is timed as the minimal program is
// written — clear + draw + glReadPixels — its rows left as GL reads them (flipped after the
// frames, for the comparison).
void frame(const Contender& c, const Scene& scene, const RenderOptions& options, Image& target) {
    if (auto* baseline = c.name == "baseline" ? dynamic_cast<baseline::Baseline*>(c.renderer) : nullptr)
        baseline->frame(scene, options, target);
    else
        c.renderer->render(scene, options, target);
}

double median(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    std::size_t n = ms.size();
    return n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
}

void summarize(const std::vector<double>& ms, Timing& t) {
    t.medianMs = median(ms);
    t.minMs = *std::min_element(ms.begin(), ms.end());
    t.maxMs = *std::max_element(ms.begin(), ms.end());
}

// The median of each pass's time over the frames' stats.
StageTimes medianStages(const std::vector<StageTimes>& frames) {
    auto of = [&](double StageTimes::*pass) {
        std::vector<double> ms;
        for (const StageTimes& f : frames) ms.push_back(f.*pass);
        return median(std::move(ms));
    };
    return {of(&StageTimes::vertexMs), of(&StageTimes::geometryMs), of(&StageTimes::shadowMs),
            of(&StageTimes::tileMs)};
}

} // namespace

std::vector<Timing> measure(std::span<const Contender> contenders, const Scene& scene, const RenderOptions& options,
                            int warmup, int frames) {
    std::vector<Timing> timings;
    std::vector<RenderOptions> own(contenders.size(), options);
    for (std::size_t i = 0; i < contenders.size(); ++i) {
        const Contender& c = contenders[i];
        if (c.msaa) own[i].msaa = c.msaa;
        timings.push_back(
            {c.name, "", options.width, options.height, options.threads, frames, triangleCount(scene), own[i].msaa});
    }
    std::vector<std::vector<double>> ms(contenders.size());
    std::vector<std::vector<StageTimes>> stages(contenders.size());
    // Round-robin: on a shared machine the load drifts over seconds, and each round gives
    // every back end the same share of it. Every frame of a back end renders into the same
    // Image, so no time includes allocating (and page-faulting) a new 8 MB picture.
    for (int round = 0; round < warmup + frames; ++round)
        for (std::size_t i = 0; i < contenders.size(); ++i) {
            auto start = std::chrono::steady_clock::now();
            frame(contenders[i], scene, own[i], timings[i].last);
            auto end = std::chrono::steady_clock::now();
            if (round < warmup) continue;
            ms[i].push_back(std::chrono::duration<double, std::milli>(end - start).count());
            stages[i].push_back(contenders[i].renderer->lastStats().stages);
        }
    for (std::size_t i = 0; i < contenders.size(); ++i) {
        Timing& t = timings[i];
        if (contenders[i].name == "baseline") baseline::flipRows(t.last);
        t.renderer = contenders[i].renderer->description(); // after the frames: soft names its threads
        t.stats = contenders[i].renderer->lastStats();
        summarize(ms[i], t);
        if (t.backend == "soft") t.stages = medianStages(stages[i]);
    }
    return timings;
}

} // namespace phong::cli
