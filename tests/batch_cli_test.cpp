// `phong batch JOBS.jsonl`: every line checked before the first render, each job's output
// byte-identical to `phong render` with the same things as options, failures listed in
// JOBS.failed.jsonl for a rerun, and a killed run that leaves only whole files and resumes.
#include "image/png.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <signal.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace phong::testing {
namespace {

namespace fs = std::filesystem;

int count(const std::string& text, const std::string& needle) {
    int n = 0;
    for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
    return n;
}

// `n` teapot jobs, 48×48, each with its own eye: out/NNN.png.
std::string teapotJobs(int n, const std::string& size = "48x48") {
    std::string jobs;
    for (int i = 0; i < n; ++i) {
        char line[256];
        std::snprintf(line, sizeof line,
                      R"({"mesh": "builtin:teapot", "size": "%s", "camera": {"eye": [%d, 25, 30]}, )"
                      R"("output": "out/%03d.png"})",
                      size.c_str(), i % 60 - 30, i);
        jobs += std::string(line) + "\n";
    }
    return jobs;
}

TEST(BatchCli, BadLinesAreExitThreeNamingEachLineAndPointerBeforeAnyRender) {
    auto dir = freshTempDir("batch-bad-lines");
    std::string jobs = (dir / "jobs.jsonl").string();
    writeFile(jobs, R"({"mesh": "builtin:teapot", "size": "32x32", "output": "good.png"})"
                    "\n"
                    R"({"mesh": "builtin:teapot", "camera": {"eye": [1, 2]}, "output": "a.png"})"
                    "\n\n" // a blank line is skipped, and still counted
                    R"({"mesh": "builtin:teapot", "output": "b.png")"
                    "\n"
                    R"({"mesh": "builtin:teapot", "colour": 1, "output": "c.png"})"
                    "\n"
                    R"({"scene": "s.json", "mesh": "builtin:cube", "output": "d.png"})"
                    "\n"
                    R"({"mesh": "builtin:cube", "shading": "gouraud", "output": "e.png"})"
                    "\n"
                    R"({"mesh": "builtin:cube", "output": "good.png"})"
                    "\n"
                    R"({"mesh": "builtin:cube"})"
                    "\n"
                    R"({"mesh": "builtin:dragon", "output": "f.png"})"
                    "\n");
    RunResult r = runPhong("batch " + jobs);
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find(jobs + ":2: /camera/eye: expected [X, Y, Z]"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(jobs + ":4: invalid JSON"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(jobs + ":5: /colour: unknown key"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(jobs + ":6: expected exactly one of \"mesh\", \"scene\" or \"objects\""), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(jobs + ":7: /shading: expected \"fragment\", \"vertex\", \"none\" or \"flat\""),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(jobs + ":8: /output: '" + (dir / "good.png").string() + "' is also the output of line 1"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(jobs + ":9: missing required key 'output'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(jobs + ":10: /mesh: unknown built-in 'builtin:dragon'"), std::string::npos) << r.err;
    EXPECT_EQ(count(r.err, "\n"), 8) << r.err;  // one line per bad line
    EXPECT_FALSE(fs::exists(dir / "good.png")); // nothing rendered while any line is wrong
}

TEST(BatchCli, AMissingMeshFailsItsJobOnlyAndIsListedForARerun) {
    auto dir = freshTempDir("batch-missing-mesh");
    std::string jobs = (dir / "jobs.jsonl").string();
    std::string bad = R"({"mesh": "nope.obj", "size": "32x32", "output": "b.png"})";
    writeFile(jobs, R"({"mesh": "builtin:cube", "size": "32x32", "output": "a.png"})"
                    "\n" +
                        bad + "\n" + R"({"mesh": "builtin:sphere", "size": "32x32", "output": "c.png"})" + "\n");
    RunResult r = runPhong("batch --workers 2 " + jobs);
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find(jobs + ":2: " + (dir / "nope.obj").string() + ": cannot open"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("3 jobs: 2 rendered, 0 skipped, 1 failed"), std::string::npos) << r.out;
    EXPECT_EQ(readPng((dir / "a.png").string()).width, 32);
    EXPECT_EQ(readPng((dir / "c.png").string()).width, 32);
    EXPECT_FALSE(fs::exists(dir / "b.png"));
    std::string failed = (dir / "jobs.failed.jsonl").string();
    EXPECT_EQ(readFile(failed), bad + "\n");
    // The failed list is a jobs file: once the mesh is there, the rerun completes the set.
    writeFile((dir / "nope.obj").string(), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    RunResult rerun = runPhong("batch " + failed);
    EXPECT_EQ(rerun.exitCode, 0) << rerun.err;
    EXPECT_EQ(readPng((dir / "b.png").string()).width, 32);
    EXPECT_FALSE(fs::exists(dir / "jobs.failed.failed.jsonl"));
}

TEST(BatchCli, FailFastStopsAndListsTheJobsNotRun) {
    auto dir = freshTempDir("batch-fail-fast");
    std::string jobs = (dir / "jobs.jsonl").string();
    writeFile(jobs, R"({"mesh": "nope.obj", "output": "x.png"})"
                    "\n" +
                        teapotJobs(20));
    RunResult r = runPhong("batch --workers 1 --fail-fast " + jobs);
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.out.find("0 rendered, 0 skipped, 1 failed, 20 not run"), std::string::npos) << r.out;
    EXPECT_EQ(readFile((dir / "jobs.failed.jsonl").string()), readFile(jobs)); // all of it, to rerun
}

// Each job's output, byte for byte, is what `phong render` writes given the same as options.
TEST(BatchCli, OutputsAreByteIdenticalToPhongRender) {
    auto dir = freshTempDir("batch-vs-render");
    std::string d = dir.string() + "/";
    writeFile(d + "tri.obj", "v -1 0 0\nv 1 0 0\nv 0 2 0\nv 0 1 -1\nf 1 2 3\nf 1 3 4\n");
    writeFile(d + "s.json", R"({"size": "40x30", "camera": {"eye": [0, 10, 40]},
                                "objects": [{"mesh": "builtin:sphere", "material": {"diffuse": [1, 0.5, 0.2]}}]})");
    struct Case {
        const char* job;
        std::string options;
    };
    const Case cases[] = {
        {R"("mesh": "builtin:teapot", "size": "48x40", "camera": {"eye": [10, 20, 40], "fovy": 45})",
         "builtin:teapot --size 48x40 --eye 10,20,40 --fovy 45"},
        {R"("mesh": "builtin:teapot", "size": "48x48", "shading": "vertex", "specular": "blinn", "cull": "back")",
         "builtin:teapot --size 48x48 --shading vertex --specular blinn --cull back"},
        {R"("mesh": "tri.obj", "size": "40x40", "background": [0, 0, 1], "material": {"shininess": 20})",
         d + "tri.obj --size 40x40 --background 0,0,1 --shininess 20"},
        {R"("scene": "s.json", "camera": {"at": [0, 2, 0]}, "lights": [{"type": "point", "position": [20, 20, 20]}])",
         "--scene " + d + "s.json --at 0,2,0 --light point:pos=20,20,20"},
        {R"("scene": "s.json", "size": "24x24", "twoSided": true, "backend": "soft")",
         "--scene " + d + "s.json --size 24x24 --two-sided --backend soft"},
        {R"("objects": [{"mesh": "builtin:cube"}], "size": "32x32", "shading": "flat")",
         "--scene " + d + "inline.json --size 32x32 --shading flat"},
    };
    writeFile(d + "inline.json", R"({"objects": [{"mesh": "builtin:cube"}]})");
    std::string jobs;
    for (std::size_t i = 0; i < std::size(cases); ++i)
        jobs += std::string("{") + cases[i].job + ", \"output\": \"out/" + std::to_string(i) + ".png\"}\n";
    writeFile(d + "jobs.jsonl", jobs);
    RunResult batch = runPhong("batch --workers 2 " + d + "jobs.jsonl");
    ASSERT_EQ(batch.exitCode, 0) << batch.err;
    for (std::size_t i = 0; i < std::size(cases); ++i) {
        std::string expected = d + "render" + std::to_string(i) + ".png";
        RunResult render = runPhong("render " + cases[i].options + " -o " + expected);
        ASSERT_EQ(render.exitCode, 0) << cases[i].options << ": " << render.err;
        std::string got = readFile(d + "out/" + std::to_string(i) + ".png");
        EXPECT_FALSE(got.empty()) << i;
        EXPECT_TRUE(got == readFile(expected)) << "job " << i << " differs from render " << cases[i].options;
    }
}

TEST(BatchCli, ProgressIsOneLinePerFivePercentOffATerminal) {
    auto dir = freshTempDir("batch-progress");
    writeFile((dir / "jobs.jsonl").string(), teapotJobs(40, "16x16"));
    RunResult r = runPhong("batch " + (dir / "jobs.jsonl").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(count(r.err, "phong: batch "), 20) << r.err;
    EXPECT_NE(r.err.find("phong: batch 100% 40/40 jobs"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("40 jobs: 40 rendered, 0 skipped, 0 failed, 0 not run"), std::string::npos) << r.out;
    RunResult again = runPhong("batch --resume " + (dir / "jobs.jsonl").string());
    EXPECT_EQ(again.exitCode, 0) << again.err;
    EXPECT_NE(again.out.find("0 rendered, 40 skipped"), std::string::npos) << again.out;
}

// Starts `phong batch ARGS` (stdout and stderr to /dev/null) and returns its pid.
pid_t startBatch(const std::vector<std::string>& args) {
    pid_t pid = fork();
    if (pid == 0) {
        freopen("/dev/null", "w", stdout);
        freopen("/dev/null", "w", stderr);
        std::vector<char*> argv{const_cast<char*>(PHONG_BINARY), const_cast<char*>("batch")};
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(PHONG_BINARY, argv.data());
        _exit(127);
    }
    return pid;
}

std::size_t pngCount(const fs::path& folder) {
    std::size_t n = 0;
    std::error_code ignored;
    for (const auto& e : fs::directory_iterator(folder, ignored)) n += e.path().extension() == ".png";
    return n;
}

// Kills the run with `signal` once `atLeast` outputs exist (bounded: 30 s); returns its wait status.
int killWhenStarted(pid_t pid, const fs::path& out, std::size_t atLeast, int signal) {
    auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (pngCount(out) < atLeast && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    kill(pid, signal);
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
}

// Every file in `folder` is a whole PNG: no partial file, no temporary left behind.
void expectOnlyWholePngs(const fs::path& folder) {
    for (const auto& e : fs::directory_iterator(folder)) {
        EXPECT_EQ(e.path().extension(), ".png") << e.path();
        EXPECT_NO_THROW(readPng(e.path().string())) << e.path();
    }
}

TEST(BatchCli, SigkillMidRunThenResumeCompletesTheSetWithNoPartialFile) {
    auto dir = freshTempDir("batch-sigkill");
    constexpr int kJobs = 400;
    std::string jobs = (dir / "jobs.jsonl").string();
    writeFile(jobs, teapotJobs(kJobs, "64x64"));
    int status = killWhenStarted(startBatch({"--workers", "2", jobs}), dir / "out", 20, SIGKILL);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
    std::size_t before = pngCount(dir / "out");
    EXPECT_LT(before, std::size_t(kJobs));
    RunResult resumed = runPhong("batch --workers 2 --resume " + jobs);
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
    EXPECT_NE(resumed.out.find(std::to_string(kJobs - before) + " rendered, " + std::to_string(before) + " skipped"),
              std::string::npos)
        << resumed.out;
    EXPECT_EQ(pngCount(dir / "out"), std::size_t(kJobs));
    expectOnlyWholePngs(dir / "out"); // the killed run's temporaries are gone too
    // The union is the set an uninterrupted run writes, byte for byte.
    fs::create_directories(dir / "ref");
    for (int i : {0, 1, 2, 3}) {
        char name[16];
        std::snprintf(name, sizeof name, "%03d.png", i * 133);
        RunResult render = runPhong("render builtin:teapot --size 64x64 --eye " + std::to_string((i * 133) % 60 - 30) +
                                    ",25,30 -o " + (dir / "ref" / name).string());
        ASSERT_EQ(render.exitCode, 0) << render.err;
        EXPECT_TRUE(readFile((dir / "out" / name).string()) == readFile((dir / "ref" / name).string())) << name;
    }
}

TEST(BatchCli, SigintStopsAfterTheJobsInFlightAndListsTheRest) {
    auto dir = freshTempDir("batch-sigint");
    std::string jobs = (dir / "jobs.jsonl").string();
    writeFile(jobs, teapotJobs(400, "64x64"));
    int status = killWhenStarted(startBatch({"--workers", "2", jobs}), dir / "out", 20, SIGINT);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
    expectOnlyWholePngs(dir / "out");
    std::string failed = readFile((dir / "jobs.failed.jsonl").string());
    EXPECT_EQ(std::size_t(count(failed, "\n")) + pngCount(dir / "out"), 400u); // each job rendered or listed
}

} // namespace
} // namespace phong::testing
