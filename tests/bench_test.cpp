// `phong bench` as DESIGN.md §3 specifies it: both back ends in one run, the same scene,
// size and thread count, and with --json the keys backend, renderer, width, height,
// triangles, threads, frames, median_ms, min_ms, max_ms. Times are only checked for sense
// (min ≤ median ≤ max, positive): tests never judge speed.
#include "support/run_phong.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace phong::testing {
namespace {

nlohmann::json benchJson(const std::string& args) {
    RunResult r = runPhong("bench " + args + " --json");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return nlohmann::json::parse(r.out);
}

TEST(Bench, JsonHasBothBackEndsWithTheDesignsKeysAndTheThreadCountUsed) {
    const nlohmann::json runs = benchJson("--size 96x64 --frames 3 --warmup 1 --threads 1");
    ASSERT_TRUE(runs.is_array());
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(runs[0]["backend"], "gl");
    EXPECT_EQ(runs[1]["backend"], "soft");
    for (const nlohmann::json& run : runs) {
        for (const char* key : {"backend", "renderer", "width", "height", "triangles", "threads", "frames", "median_ms",
                                "min_ms", "max_ms"})
            EXPECT_TRUE(run.contains(key)) << key;
        EXPECT_EQ(run["width"], 96);
        EXPECT_EQ(run["height"], 64);
        EXPECT_EQ(run["threads"], 1);
        EXPECT_EQ(run["frames"], 3);
        EXPECT_EQ(run["triangles"], 2 * 32 * 16 * 16); // the chapter's teapot
        const double lo = run["min_ms"], mid = run["median_ms"], hi = run["max_ms"];
        EXPECT_GT(lo, 0.0);
        EXPECT_LE(lo, mid);
        EXPECT_LE(mid, hi);
    }
    EXPECT_EQ(runs[0]["renderer"].get<std::string>().rfind("gl: ", 0), 0u);
    // The soft renderer names the threads it rendered with, not the machine's core count.
    EXPECT_NE(runs[1]["renderer"].get<std::string>().find(", 1 thread"), std::string::npos) << runs[1]["renderer"];
}

TEST(Bench, BackendsOptionChoosesWhichRunAndBadValuesAreUsageErrors) {
    const nlohmann::json runs =
        benchJson("builtin:cube --size 32x32 --frames 1 --warmup 0 --backends soft --threads 2");
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0]["backend"], "soft");
    EXPECT_EQ(runs[0]["triangles"], 12);
    EXPECT_NE(runs[0]["renderer"].get<std::string>().find(", 2 threads"), std::string::npos) << runs[0]["renderer"];
    for (const char* bad : {"--backends vulkan", "--frames 0", "--warmup -1"}) {
        RunResult r = runPhong(std::string("bench --size 32x32 ") + bad);
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
        EXPECT_NE(r.err.find(std::string(bad).substr(0, std::string(bad).find(' '))), std::string::npos) << r.err;
    }
}

} // namespace
} // namespace phong::testing
