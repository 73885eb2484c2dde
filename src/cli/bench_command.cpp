// `phong bench [MESH] [render options] --frames N [--backends baseline,gl,soft] [--threads T] [--json]`
// `phong bench --suite [NAME,NAME...]`
// `phong bench --load FILE [--runs N] [--threads T] [--json]` (bench_load.hpp)
// Times, per back end in this one process, frame start until the RGBA8 pixels are in host
// memory (glReadPixels included for gl and the baseline), after warm-up frames, the back ends
// taking turns frame by frame; prints medians side by side. With --suite, the repository's scenes (bench_suite.hpp)
// instead of one (bench_report.hpp prints them).
#include "cli/backend.hpp"
#include "cli/bench_load.hpp"
#include "cli/bench_measure.hpp"
#include "cli/bench_report.hpp"
#include "cli/commands.hpp"
#include "cli/parse.hpp"
#include "image/compare.hpp"

#include <phong/error.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace phong::cli {

namespace {

void printJson(const std::vector<Timing>& timings) {
    nlohmann::json out = nlohmann::json::array();
    for (const Timing& t : timings) out.push_back(jsonOf(t));
    std::cout << out.dump(2) << "\n";
}

// With `--msaa 1,4` a row names its sample count too: "soft@4x".
std::string rowName(const std::vector<Timing>& timings, const Timing& t) {
    for (const Timing& u : timings)
        if (u.msaa != t.msaa) return t.backend + "@" + std::to_string(t.msaa) + "x";
    return t.backend;
}

void printTable(const std::vector<Timing>& timings) {
    std::printf("%-8s %10s %10s %8s %10s %10s %10s  %s\n", "backend", "size", "triangles", "threads", "median_ms",
                "min_ms", "max_ms", "renderer");
    for (const Timing& t : timings) {
        std::string size = std::to_string(t.width) + "x" + std::to_string(t.height);
        std::printf("%-8s %10s %10zu %8d %10.2f %10.2f %10.2f  %s\n", rowName(timings, t).c_str(), size.c_str(),
                    t.triangles, t.threads, t.medianMs, t.minMs, t.maxMs, t.renderer.c_str());
    }
    for (const Timing& t : timings)
        if (t.backend == "soft")
            std::printf("%s: %s\n", rowName(timings, t).c_str(), describeStages(t.stages).c_str());
    for (std::size_t i = 1; i < timings.size(); ++i) {
        const Timing &a = timings[0], &b = timings[i];
        Comparison c = compare(a.last, b.last);
        std::printf("%s/%s median ratio %.2f; images: PSNR %.1f dB, %.3f%% of pixels within 2 LSB\n",
                    rowName(timings, b).c_str(), rowName(timings, a).c_str(), b.medianMs / a.medianMs, c.psnr,
                    100.0 * c.fractionWithin(2));
    }
}

// [issue 17] `--msaa 1,4`: the sample counts to time each back end at, round by round, so that
// the cost of 4× against 1× is measured side by side in one run; one value (or none): as given.
std::vector<int> msaaSweep(SceneOptions& o) {
    if (!o.msaa || o.msaa->find(',') == std::string::npos) return {0};
    std::vector<int> counts;
    std::stringstream in(*o.msaa);
    for (std::string one; std::getline(in, one, ',');) {
        SceneOptions single = o;
        single.msaa = one;
        counts.push_back(buildRenderOptions(single).msaa); // checks it as --msaa does
    }
    if (counts.size() != std::size_t(std::count(o.msaa->begin(), o.msaa->end(), ',')) + 1)
        throw usageError("--msaa: expected 1, 4 or a list of them like 1,4, got '" + *o.msaa + "'");
    o.msaa = std::to_string(counts.front());
    return counts;
}

} // namespace

BenchCommand::BenchCommand(CLI::App& app) {
    command_ = app.add_subcommand("bench", "Time frames on each back end, side by side in one run");
    addSceneOptions(*command_, scene_);
    // bench times every back end of --backends; --backend would be ignored, so it is not offered.
    command_->remove_option(command_->get_option("--backend"));
    command_->get_option("--msaa")->description(
        "1|4 samples per pixel, or a list (1,4): each back end timed at each, round by round "
        "(with --suite one value) [1]");
    framesOption_ = command_->add_option("--frames", frames_, "timed frames per back end [20; 5 with --suite]");
    warmupOption_ = command_->add_option("--warmup", warmup_, "untimed frames first [3; 1 with --suite]");
    backendsOption_ =
        command_->add_option("--backends", backends_, "comma-separated: baseline,gl,soft [gl,soft; all with --suite]");
    suiteOption_ = command_
                       ->add_option("--suite", suite_,
                                    "time the repository's scenes (all, or NAME,NAME...) at 1920x1080 unless --size; "
                                    "each scene brings its mesh, lights and shading: only --size, --threads and --msaa apply")
                       ->expected(0, 1);
    command_->add_flag("--json", json_, "print a JSON array instead of a table");
    loadOption_ = command_->add_option("--load", load_,
                                       "time loading FILE (any MESH format; --threads parse it) instead of frames: "
                                       "median seconds, MB/s, triangles/s");
    command_->add_option("--runs", runs_, "loads to time with --load [5]");
}

int BenchCommand::run() {
    if (loadOption_->count() > 0) {
        if (suiteOption_->count() > 0) throw usageError("--load and --suite: give one or the other");
        if (scene_.threads < 0 || scene_.threads > 1024) throw usageError("--threads: expected 0 (all cores) to 1024");
        return runLoadBench({load_, runs_, scene_.threads, json_});
    }
    const bool suite = suiteOption_->count() > 0;
    if (suite && framesOption_->count() == 0) frames_ = 5;
    if (suite && warmupOption_->count() == 0) warmup_ = 1;
    if (frames_ < 1 || frames_ > 100000) throw usageError("--frames: expected 1..100000");
    if (warmup_ < 0 || warmup_ > 1000) throw usageError("--warmup: expected 0..1000");
    if (suite && backendsOption_->count() == 0) backends_ = "baseline,gl,soft";
    std::vector<std::string> names = splitBackends(backends_);
    if (suite) {
        if (scene_.msaa && scene_.msaa->find(',') != std::string::npos)
            throw usageError("--suite times one sample count a run: give --msaa 1 or --msaa 4, not '" + *scene_.msaa + "'");
        if (!scene_.sizeGiven) scene_.size = "1920x1080";
        RenderOptions options = buildRenderOptions(scene_);
        options.threads = resolveThreads(options.threads);
        return runSuite({suiteNames(suite_), names, options, warmup_, frames_, json_});
    }
    const std::vector<int> sweep = msaaSweep(scene_);
    Scene scene = buildScene(scene_);
    RenderOptions options = buildRenderOptions(scene_);
    options.threads = resolveThreads(options.threads);
    BenchRenderers renderers(options.threads);
    std::vector<Contender> contenders;
    for (const std::string& name : names) {
        if (std::optional<std::string> why = cannotDraw(name, scene, options))
            (json_ ? std::cerr : std::cout) << name << ": skipped: " << *why << "\n";
        else
            for (int msaa : sweep) contenders.push_back({name, &renderers.get(name), msaa});
    }
    std::vector<Timing> timings = measure(contenders, scene, options, warmup_, frames_);
    json_ ? printJson(timings) : printTable(timings);
    return 0;
}

} // namespace phong::cli
