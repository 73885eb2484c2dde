// `phong bench` as DESIGN.md §3 specifies it: both back ends in one run, the same scene,
// size and thread count, and with --json the keys backend, renderer, width, height,
// triangles, threads, frames, median_ms, min_ms, max_ms; `--backends baseline` and `--suite`
// (rows and JSON keys, the soft renderer's counts on every row, the baseline's ratio to
// itself, skipped rows with their reason). Times are only checked for sense (min ≤ median ≤
// max, positive): tests never judge speed.
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"
#include "support/test_files.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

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
    // Soft alone times its passes: their medians, none longer than the slowest frame.
    EXPECT_FALSE(runs[0].contains("stages_ms"));
    for (const char* pass : {"vertex", "geometry", "shadows", "tiles"}) {
        const double ms = runs[1]["stages_ms"][pass];
        EXPECT_GE(ms, 0.0) << pass;
        EXPECT_LE(ms, runs[1]["max_ms"].get<double>()) << pass;
    }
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

TEST(BenchSuite, JsonRowsPerSceneAndBackEndWithCountsRatiosAndSkips) {
    const nlohmann::json rows =
        benchJson("--suite plane-magnified,lights-8 --size 64x48 --frames 1 --warmup 0 --threads 1");
    ASSERT_TRUE(rows.is_array());
    ASSERT_EQ(rows.size(), 6u); // 2 scenes × baseline, gl, soft
    const char* backends[] = {"baseline", "gl", "soft"};
    for (std::size_t i = 0; i < 3; ++i) {
        const nlohmann::json& r = rows[i];
        EXPECT_EQ(r["scene"], "plane-magnified");
        EXPECT_EQ(r["backend"], backends[i]);
        for (const char* key : {"renderer", "width", "height", "triangles", "threads", "frames", "median_ms", "min_ms",
                                "max_ms", "fragments_shaded", "ns_per_fragment_per_thread", "triangles_per_s",
                                "baseline_ratio", "within_1lsb_of_gl"})
            EXPECT_TRUE(r.contains(key)) << key;
        EXPECT_EQ(r["fragments_shaded"], 64 * 48) << "every pixel, once, whatever the back end";
        EXPECT_EQ(r["triangles"], 2);
        EXPECT_EQ(r["threads"], 1);
        EXPECT_GT(r["ns_per_fragment_per_thread"].get<double>(), 0.0);
        EXPECT_GE(r["within_1lsb_of_gl"].get<double>(), 0.999);
        // soft alone times its passes (RenderStats::stages): medians, each ≥ 0, the tiles' > 0.
        EXPECT_EQ(r.contains("stages_ms"), i == 2) << r;
    }
    for (const char* pass : {"vertex", "geometry", "shadows", "tiles"}) {
        ASSERT_TRUE(rows[2]["stages_ms"].contains(pass)) << pass;
        EXPECT_GE(rows[2]["stages_ms"][pass].get<double>(), 0.0) << pass;
    }
    EXPECT_GT(rows[2]["stages_ms"]["tiles"].get<double>(), 0.0);
    EXPECT_LE(rows[2]["stages_ms"]["tiles"].get<double>(), rows[2]["max_ms"].get<double>());
    EXPECT_DOUBLE_EQ(rows[0]["baseline_ratio"].get<double>(), 1.0);
    EXPECT_EQ(rows[0]["renderer"].get<std::string>().rfind("baseline: ", 0), 0u);
    EXPECT_EQ(rows[3]["scene"], "lights-8");
    EXPECT_EQ(rows[3]["backend"], "baseline");
    EXPECT_NE(rows[3]["skipped"].get<std::string>().find("8 lights"), std::string::npos) << rows[3];
    EXPECT_TRUE(rows[4]["baseline_ratio"].is_null()) << "no baseline to compare with";
    EXPECT_GT(rows[5]["fragments_shaded"].get<int>(), 0);
}

TEST(BenchSuite, TableNamesEveryBackEndAndTheSkipReason) {
    RunResult r = runPhong("bench --suite teapot-flat --size 48x32 --frames 1 --warmup 0 --threads 1");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("teapot-flat"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("baseline  skipped: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\n  gl "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\n  soft "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(median ms of each pass)"), std::string::npos) << r.out;
}

TEST(BenchSuite, UnknownSceneIsAUsageErrorNamingTheScenes) {
    RunResult r = runPhong("bench --suite teapot,nosuch --size 32x32");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("--suite: unknown scene 'nosuch'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("plane-magnified"), std::string::npos) << r.err;
}

TEST(Bench, BaselineColumnBesideGlAndSoftOnTheChaptersScene) {
    const nlohmann::json runs = benchJson("--size 64x48 --frames 1 --warmup 0 --threads 1 --backends baseline,gl,soft");
    ASSERT_EQ(runs.size(), 3u);
    EXPECT_EQ(runs[0]["backend"], "baseline");
    RunResult r = runPhong("bench --size 32x32 --frames 1 --warmup 0 --backends baseline,soft --shading vertex");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("baseline: skipped: "), std::string::npos) << r.out;
}

// Issue 17: `--msaa 1,4` times each back end at both sample counts in one run, round by round:
// a row per count (JSON key msaa; the table names them soft@1x, soft@4x, with their ratio).
TEST(Bench, MsaaListTimesEachSampleCountSideBySide) {
    const std::string args = "builtin:cube --size 32x32 --frames 1 --warmup 0 --backends soft --threads 1 --msaa 1,4";
    const nlohmann::json runs = benchJson(args);
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(runs[0]["backend"], "soft");
    EXPECT_EQ(runs[1]["backend"], "soft");
    EXPECT_EQ(runs[0]["msaa"], 1);
    EXPECT_EQ(runs[1]["msaa"], 4);
    RunResult table = runPhong("bench " + args);
    ASSERT_EQ(table.exitCode, 0) << table.err;
    EXPECT_NE(table.out.find("soft@4x/soft@1x median ratio"), std::string::npos) << table.out;
    EXPECT_NE(table.out.find("soft@4x: vertex "), std::string::npos) << "each row's passes: " << table.out;
    for (const char* bad : {"--msaa 1,3", "--msaa 1,", "--msaa x,4"}) {
        RunResult r = runPhong(std::string("bench builtin:cube --size 32x32 --backends soft ") + bad);
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
        EXPECT_NE(r.err.find("--msaa"), std::string::npos) << r.err;
    }
}

// The suite at --msaa 4: its rows say so, the baseline (one sample per pixel) declines it, and a
// list of sample counts is refused in one line.
TEST(BenchSuite, MsaaTimesTheSuitesScenesAtThatSampleCount) {
    const nlohmann::json runs = benchJson(
        "--suite plane-magnified --size 64x48 --frames 1 --warmup 0 --threads 1 --backends baseline,soft --msaa 4");
    ASSERT_EQ(runs.size(), 2u) << runs.dump();
    EXPECT_EQ(runs[0]["backend"], "baseline");
    EXPECT_EQ(runs[0]["skipped"], "it draws one sample per pixel");
    EXPECT_EQ(runs[1]["backend"], "soft");
    EXPECT_EQ(runs[1]["msaa"], 4);
    // The full-frame plane's pixels, and once more those on its diagonal that hold both triangles.
    EXPECT_GT(runs[1]["fragments_shaded"].get<int>(), 64 * 48);
    RunResult r = runPhong("bench --suite plane-magnified --size 32x32 --msaa 1,4");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("--suite times one sample count"), std::string::npos) << r.err;
}

} // namespace
} // namespace phong::testing

namespace phong::testing {
namespace {

// `phong bench --load FILE`: N timed loads of one file; the JSON names the file's bytes, the
// triangles loaded and the runs, and MB/s and triangles/s are those over the median.
TEST(BenchLoad, JsonReportsBytesTrianglesRunsAndRatesOfTheMedian) {
    std::filesystem::path dir = freshTempDir("bench-load");
    std::string path = (dir / "quad.obj").string();
    writeText(path, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 1 3 4\n");
    RunResult r = runPhong("bench --load " + path + " --runs 3 --threads 2 --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json out = nlohmann::json::parse(r.out);
    EXPECT_EQ(out["file"], path);
    EXPECT_EQ(out["bytes"], double(std::filesystem::file_size(path)));
    EXPECT_EQ(out["triangles"], 3);
    EXPECT_EQ(out["runs"], 3);
    const double lo = out["min_s"], mid = out["median_s"], hi = out["max_s"];
    EXPECT_GT(lo, 0.0);
    EXPECT_LE(lo, mid);
    EXPECT_LE(mid, hi);
    EXPECT_DOUBLE_EQ(out["mb_per_s"].get<double>(), out["bytes"].get<double>() / 1e6 / mid);
    EXPECT_DOUBLE_EQ(out["triangles_per_s"].get<double>(), 3.0 / mid);
}

TEST(BenchLoad, BadFileIsExit3AndBadOptionsAreUsageErrors) {
    std::string missing = (freshTempDir("bench-load-bad") / "none.obj").string();
    RunResult r = runPhong("bench --load " + missing);
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find(missing + ": cannot open"), std::string::npos) << r.err;
    for (const char* bad : {"--runs 0", "--suite", "--threads -1"}) {
        r = runPhong(std::string("bench --load builtin:cube ") + bad);
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
    }
}

} // namespace
} // namespace phong::testing
