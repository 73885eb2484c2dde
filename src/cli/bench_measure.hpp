// Timing frames for `phong bench`: consumes a back end's name (baseline, gl, soft), a scene
// and options; produces the medians and the renderer's counters of the last frame. Shared by
// the single-scene table and the suite (bench_report.cpp).
#pragma once

#include <phong/image.hpp>
#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace phong::cli {

struct Timing {
    std::string backend, renderer;
    int width = 0, height = 0, threads = 0, frames = 0;
    std::size_t triangles = 0;
    int msaa = 1; // issue 17: the samples per pixel it rendered with
    double medianMs = 0, minMs = 0, maxMs = 0;
    RenderStats stats; // the back end's own counters (zeros for gl and baseline)
    // soft: the median of each pass's time over the timed frames (RenderStats::stages), each
    // pass on its own, so they need not add up to medianMs; zeros for gl and baseline.
    StageTimes stages;
    Image last;
};

// "baseline,gl,soft" → the names, each checked (usageError naming --backends).
std::vector<std::string> splitBackends(const std::string& list);

// The back ends of one bench run, each made once (gl and baseline on llvmpipe with
// LP_NUM_THREADS = threads, set before their context exists) and kept for every scene.
class BenchRenderers {
  public:
    explicit BenchRenderers(int threads) : threads_(threads) {}
    Renderer& get(const std::string& name);

  private:
    int threads_;
    std::map<std::string, std::unique_ptr<Renderer>> renderers_;
};

// Why `backend` cannot draw the scene (only the baseline has limits), or nothing.
std::optional<std::string> cannotDraw(const std::string& backend, const Scene& scene, const RenderOptions& options);

// A back end to time: its name (baseline, gl, soft) and renderer; with `msaa` (issue 17:
// `bench --msaa 1,4`) its sample count instead of the options'.
struct Contender {
    std::string name;
    Renderer* renderer = nullptr;
    int msaa = 0; // 0: the options' own
};

// `warmup` untimed rounds, then `frames` timed ones; in each round every contender renders
// one frame, timed from the start of render() until the RGBA8 pixels are in host memory.
// One Timing per contender, in their order.
std::vector<Timing> measure(std::span<const Contender> contenders, const Scene& scene, const RenderOptions& options,
                            int warmup, int frames);

std::size_t triangleCount(const Scene& scene);

// "vertex 0.09, geometry 0.22, shadows 0.00, tiles 1.90 (median ms of each pass)": the line both
// bench tables print under soft's row.
std::string describeStages(const StageTimes& stages);

// The keys of DESIGN.md §3: backend, renderer, width, height, triangles, threads, frames,
// median_ms, min_ms, max_ms; and for soft stages_ms: {vertex, geometry, shadows, tiles}.
nlohmann::json jsonOf(const Timing& t);

} // namespace phong::cli
