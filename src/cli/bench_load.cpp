// `phong bench --load FILE` (see bench_load.hpp): N loads, one after another, the median kept.

#include "cli/bench_load.hpp"

#include "cli/parse.hpp"
#include "scene/assets.hpp"

#include <phong/error.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <vector>

namespace phong::cli {

int runLoadBench(const LoadBench& bench) {
    if (bench.runs < 1 || bench.runs > 1000) throw usageError("--runs: expected 1..1000");
    std::error_code ec;
    const double bytes = double(std::filesystem::file_size(bench.path, ec));
    if (ec) throw inputError(bench.path, 0, "cannot open: " + ec.message());
    LoadOptions loud; // the first load's warnings go to stderr; the same again N times would be noise
    loud.threads = bench.threads;
    LoadOptions quiet = loud;
    quiet.onWarning = [](const std::string&) {};
    std::vector<double> seconds;
    std::size_t triangles = 0;
    for (int i = 0; i < bench.runs; ++i) {
        auto start = std::chrono::steady_clock::now();
        LoadedAsset asset = loadAsset(bench.path, i == 0 ? loud : quiet);
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        triangles = 0;
        for (const Object& o : asset.objects) triangles += o.mesh->triangleCount();
    }
    std::vector<double> sorted = seconds;
    std::sort(sorted.begin(), sorted.end());
    std::size_t n = sorted.size();
    double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    if (bench.json) {
        nlohmann::json out = {{"file", bench.path},
                              {"bytes", bytes},
                              {"triangles", triangles},
                              {"runs", bench.runs},
                              {"median_s", median},
                              {"min_s", sorted.front()},
                              {"max_s", sorted.back()},
                              {"mb_per_s", bytes / 1e6 / median},
                              {"triangles_per_s", double(triangles) / median}};
        std::cout << out.dump(2) << "\n";
        return 0;
    }
    std::printf("%s: %.1f MB, %zu triangles, %d runs (median)\n", bench.path.c_str(), bytes / 1e6, triangles,
                bench.runs);
    std::printf("%10s %10s %10s %10s %14s\n", "median_s", "min_s", "max_s", "MB/s", "triangles/s");
    std::printf("%10.3f %10.3f %10.3f %10.1f %14.4g\n", median, sorted.front(), sorted.back(), bytes / 1e6 / median,
                double(triangles) / median);
    return 0;
}

} // namespace phong::cli
