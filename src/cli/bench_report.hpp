// `phong bench --suite`: consumes the suite's scene names, the back ends and the frame
// counts; runs every scene on every back end side by side and prints, per scene and back
// end, the median ms, fragments shaded, ns per shaded fragment per thread, triangles per
// second and the frame-rate ratio to the baseline — as a table, or JSON rows.
#pragma once

#include <phong/renderer.hpp>

#include <string>
#include <vector>

namespace phong::cli {

struct SuiteRun {
    std::vector<std::string> scenes;
    std::vector<std::string> backends;
    RenderOptions options; // size and threads; each scene sets its own shading
    int warmup = 1;
    int frames = 5;
    bool json = false;
};

// "" → every scene; "a,b" → those, each checked (usageError naming --suite).
std::vector<std::string> suiteNames(const std::string& list);

// Runs and prints; returns the exit code (0).
int runSuite(const SuiteRun& run);

} // namespace phong::cli
