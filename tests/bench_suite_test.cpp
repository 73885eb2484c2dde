// `phong bench --suite` and `--backends baseline`: the rows and JSON keys, the counters that
// come from the soft renderer (a full-frame plane shades every pixel once), the baseline's
// ratio to itself, its skipped rows with their reason, and bad scene names. Times are only
// checked for sense: tests never judge speed.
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
    }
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

} // namespace
} // namespace phong::testing
