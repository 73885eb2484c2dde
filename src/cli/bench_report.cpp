// The suite's runs and its report (see bench_report.hpp). Fragments shaded come from the
// soft back end's counters (RenderStats), for every row of a scene: gl and the baseline
// shade the same covered pixels, and llvmpipe counts nothing. Each scene is built, timed on
// every back end one after the other, printed and dropped before the next is built.
#include "cli/bench_report.hpp"

#include "cli/bench_measure.hpp"
#include "cli/bench_suite.hpp"
#include "image/compare.hpp"

#include <phong/error.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

namespace phong::cli {

namespace {

struct Row {
    std::string scene, backend;
    std::optional<std::string> skipped; // why the back end cannot draw the scene
    Timing t;
    std::uint64_t fragments = 0;
    std::optional<double> baselineRatio; // baseline median ÷ this median: > 1 is faster
    std::optional<Comparison> vsGl;      // this image against gl's
};

double nsPerFragmentPerThread(const Row& r) {
    return r.fragments ? r.t.medianMs * 1e6 * double(r.t.threads) / double(r.fragments) : 0.0;
}

double trianglesPerSecond(const Row& r) { return double(r.t.triangles) / (r.t.medianMs / 1000.0); }

// The scene's rows: each back end timed, then the counts, ratios and agreement filled in.
std::vector<Row> runScene(const SuiteRun& run, const SuiteScene& s, BenchRenderers& renderers) {
    std::vector<Row> rows;
    std::vector<Contender> contenders;
    for (const std::string& backend : run.backends) {
        Row r{s.name, backend};
        r.skipped = cannotDraw(backend, s.scene, s.options);
        if (!r.skipped) contenders.push_back({backend, &renderers.get(backend)});
        rows.push_back(std::move(r));
    }
    std::vector<Timing> timings = measure(contenders, s.scene, s.options, run.warmup, run.frames);
    for (std::size_t i = 0, k = 0; i < rows.size(); ++i)
        if (!rows[i].skipped) rows[i].t = std::move(timings[k++]);
    const Row* soft = nullptr;
    const Row* baseline = nullptr;
    const Row* gl = nullptr;
    for (const Row& r : rows) {
        if (r.skipped) continue;
        if (r.backend == "soft") soft = &r;
        if (r.backend == "baseline") baseline = &r;
        if (r.backend == "gl") gl = &r;
    }
    RenderStats stats;
    if (soft)
        stats = soft->t.stats;
    else { // one untimed soft frame, for its counters
        Image image;
        renderers.get("soft").render(s.scene, s.options, image);
        stats = renderers.get("soft").lastStats();
    }
    for (Row& r : rows) {
        if (r.skipped) continue;
        r.fragments = stats.fragmentsShaded;
        if (baseline) r.baselineRatio = baseline->t.medianMs / r.t.medianMs;
        if (gl) r.vsGl = compare(gl->t.last, r.t.last);
    }
    return rows;
}

std::string agreement(const Row& r) {
    if (!r.vsGl) return "";
    if (r.vsGl->maxDiff == 0) return "identical";
    char text[64];
    std::snprintf(text, sizeof text, "%.4f%% within 1 LSB, max %d", 100.0 * r.vsGl->fractionWithin(1), r.vsGl->maxDiff);
    return text;
}

void printScene(const SuiteScene& s, const std::vector<Row>& rows) {
    std::size_t triangles = triangleCount(s.scene);
    std::uint64_t fragments = 0;
    for (const Row& r : rows)
        if (!r.skipped) fragments = r.fragments;
    std::printf("\n%s: %s\n  %zu triangles, %llu fragments shaded, %dx%d, %d threads\n", s.name.c_str(), s.what.c_str(),
                triangles, static_cast<unsigned long long>(fragments), s.options.width, s.options.height,
                s.options.threads);
    std::printf("  %-9s %10s %14s %10s %11s  %s\n", "backend", "median_ms", "ns/frag/thread", "Mtri/s", "x baseline",
                "image vs gl");
    for (const Row& r : rows) {
        if (r.skipped) {
            std::printf("  %-9s skipped: %s\n", r.backend.c_str(), r.skipped->c_str());
            continue;
        }
        std::string ratio = r.baselineRatio ? std::to_string(*r.baselineRatio).substr(0, 5) : "-";
        std::printf("  %-9s %10.2f %14.2f %10.2f %11s  %s\n", r.backend.c_str(), r.t.medianMs,
                    nsPerFragmentPerThread(r), trianglesPerSecond(r) / 1e6, ratio.c_str(), agreement(r).c_str());
        if (r.backend == "soft") std::printf("  %-9s %s\n", "", describeStages(r.t.stages).c_str());
    }
}

// Per back end, the geometric mean of its ratio to the baseline over the scenes that have one.
void printSummary(const std::vector<Row>& all, const std::vector<std::string>& backends) {
    std::printf("\n");
    for (const std::string& backend : backends) {
        double logSum = 0.0, lo = INFINITY;
        int n = 0;
        for (const Row& r : all)
            if (r.backend == backend && r.baselineRatio) {
                logSum += std::log(*r.baselineRatio);
                lo = std::min(lo, *r.baselineRatio);
                ++n;
            }
        if (n > 0 && backend != "baseline")
            std::printf("%s: x baseline over %d scenes: geometric mean %.2f, lowest %.2f\n", backend.c_str(), n,
                        std::exp(logSum / n), lo);
    }
}

// jsonOf(Timing)'s keys and scene, fragments_shaded, ns_per_fragment_per_thread,
// triangles_per_s, baseline_ratio and within_1lsb_of_gl (null where there is no baseline or
// gl row); a skipped row has scene, backend and skipped (the reason) only.
nlohmann::json jsonOf(const Row& r) {
    if (r.skipped) return {{"scene", r.scene}, {"backend", r.backend}, {"skipped", *r.skipped}};
    nlohmann::json row = jsonOf(r.t);
    row["scene"] = r.scene;
    row["fragments_shaded"] = r.fragments;
    row["ns_per_fragment_per_thread"] = nsPerFragmentPerThread(r);
    row["triangles_per_s"] = trianglesPerSecond(r);
    row["baseline_ratio"] = nullptr;
    row["within_1lsb_of_gl"] = nullptr;
    if (r.baselineRatio) row["baseline_ratio"] = *r.baselineRatio;
    if (r.vsGl) row["within_1lsb_of_gl"] = r.vsGl->fractionWithin(1);
    return row;
}

} // namespace

std::vector<std::string> suiteNames(const std::string& list) {
    if (list.empty() || list == "all") return suiteSceneNames();
    const std::vector<std::string> known = suiteSceneNames();
    std::vector<std::string> names;
    std::stringstream in(list);
    for (std::string name; std::getline(in, name, ',');) {
        if (std::find(known.begin(), known.end(), name) == known.end()) {
            std::string accepted;
            for (const std::string& k : known) accepted += (accepted.empty() ? "" : ",") + k;
            throw usageError("--suite: unknown scene '" + name + "' (accepted: " + accepted + ")");
        }
        names.push_back(name);
    }
    return names;
}

int runSuite(const SuiteRun& run) {
    BenchRenderers renderers(run.options.threads);
    std::vector<Row> all;
    for (const std::string& name : run.scenes) {
        SuiteScene s = makeSuiteScene(name, run.options.width, run.options.height);
        s.options.threads = run.options.threads;
        s.options.msaa = run.options.msaa; // the scenes' own options are single-sampled
        std::vector<Row> rows = runScene(run, s, renderers);
        if (!run.json) printScene(s, rows), std::fflush(stdout);
        for (Row& r : rows) r.t.last = Image(); // 8 MB each at 1080p
        all.insert(all.end(), rows.begin(), rows.end());
    }
    if (run.json) {
        nlohmann::json out = nlohmann::json::array();
        for (const Row& r : all) out.push_back(jsonOf(r));
        std::cout << out.dump(2) << "\n";
    } else {
        printSummary(all, run.backends);
    }
    return 0;
}

} // namespace phong::cli
