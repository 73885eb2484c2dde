// `phong bench [MESH] [render options] --frames N [--backends gl,soft] [--threads T] [--json]`
// Times, per back end in this one process, frame start until the RGBA8 pixels are in host
// memory (glReadPixels included for gl), after warm-up frames; prints medians side by side.
#include "cli/backend.hpp"
#include "cli/commands.hpp"
#include "cli/parse.hpp"
#include "image/compare.hpp"

#include <phong/error.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace phong::cli {

namespace {

struct Timing {
    std::string backend, renderer;
    int width = 0, height = 0, threads = 0, frames = 0;
    std::size_t triangles = 0;
    double medianMs = 0, minMs = 0, maxMs = 0;
    Image last;
};

std::vector<std::string> splitBackends(const std::string& list) {
    std::vector<std::string> names;
    std::stringstream in(list);
    for (std::string name; std::getline(in, name, ',');) {
        parseChoice("--backends", name, {"gl", "soft"});
        names.push_back(name);
    }
    if (names.empty()) throw usageError("--backends: expected a list of gl,soft");
    return names;
}

std::size_t triangleCount(const Scene& scene) {
    std::size_t n = 0;
    for (const Object& object : scene.objects) n += object.mesh->triangleCount();
    return n;
}

Timing measure(const std::string& name, const Scene& scene, const RenderOptions& options, int warmup, int frames) {
    if (name == "gl") // llvmpipe reads it when its screen is made, so before the context exists
        setenv("LP_NUM_THREADS", std::to_string(options.threads).c_str(), 1);
    BackendChoice backend = chooseBackend(name);
    Timing t{name, "", options.width, options.height, options.threads, frames, triangleCount(scene)};
    // Every frame renders into the same Image, as a frame loop would: neither back end's time
    // includes allocating (and page-faulting) a new 8 MB picture.
    for (int i = 0; i < warmup; ++i) backend.renderer->render(scene, options, t.last);
    std::vector<double> ms;
    for (int i = 0; i < frames; ++i) {
        auto start = std::chrono::steady_clock::now();
        backend.renderer->render(scene, options, t.last);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    t.renderer = backend.renderer->description(); // after the frames: soft names the threads it used
    std::sort(ms.begin(), ms.end());
    std::size_t n = ms.size();
    t.medianMs = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    t.minMs = ms.front();
    t.maxMs = ms.back();
    return t;
}

void printJson(const std::vector<Timing>& timings) {
    nlohmann::json out = nlohmann::json::array();
    for (const Timing& t : timings)
        out.push_back({{"backend", t.backend}, {"renderer", t.renderer}, {"width", t.width}, {"height", t.height},
                       {"triangles", t.triangles}, {"threads", t.threads}, {"frames", t.frames},
                       {"median_ms", t.medianMs}, {"min_ms", t.minMs}, {"max_ms", t.maxMs}});
    std::cout << out.dump(2) << "\n";
}

void printTable(const std::vector<Timing>& timings) {
    std::printf("%-8s %10s %10s %8s %10s %10s %10s  %s\n", "backend", "size", "triangles", "threads", "median_ms",
                "min_ms", "max_ms", "renderer");
    for (const Timing& t : timings) {
        std::string size = std::to_string(t.width) + "x" + std::to_string(t.height);
        std::printf("%-8s %10s %10zu %8d %10.2f %10.2f %10.2f  %s\n", t.backend.c_str(), size.c_str(), t.triangles,
                    t.threads, t.medianMs, t.minMs, t.maxMs, t.renderer.c_str());
    }
    for (std::size_t i = 1; i < timings.size(); ++i) {
        const Timing &a = timings[0], &b = timings[i];
        Comparison c = compare(a.last, b.last);
        std::printf("%s/%s median ratio %.2f; images: PSNR %.1f dB, %.3f%% of pixels within 2 LSB\n",
                    b.backend.c_str(), a.backend.c_str(), b.medianMs / a.medianMs, c.psnr,
                    100.0 * c.fractionWithin(2));
    }
}

} // namespace

BenchCommand::BenchCommand(CLI::App& app) {
    command_ = app.add_subcommand("bench", "Time frames on each back end, side by side in one run");
    addSceneOptions(*command_, scene_);
    // bench times every back end of --backends; --backend would be ignored, so it is not offered.
    command_->remove_option(command_->get_option("--backend"));
    command_->add_option("--frames", frames_, "timed frames per back end")->capture_default_str();
    command_->add_option("--warmup", warmup_, "untimed frames first")->capture_default_str();
    command_->add_option("--backends", backends_, "comma-separated: gl,soft")->capture_default_str();
    command_->add_flag("--json", json_, "print a JSON array instead of a table");
}

int BenchCommand::run() {
    if (frames_ < 1 || frames_ > 100000) throw usageError("--frames: expected 1..100000");
    if (warmup_ < 0 || warmup_ > 1000) throw usageError("--warmup: expected 0..1000");
    std::vector<std::string> names = splitBackends(backends_);
    Scene scene = buildScene(scene_);
    RenderOptions options = buildRenderOptions(scene_);
    options.threads = resolveThreads(options.threads);
    std::vector<Timing> timings;
    for (const std::string& name : names) timings.push_back(measure(name, scene, options, warmup_, frames_));
    json_ ? printJson(timings) : printTable(timings);
    return 0;
}

} // namespace phong::cli
