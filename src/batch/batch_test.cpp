// The batch library: each asset is read once per run however many jobs and workers use it,
// jobs in memory read like a file's lines, and a summary says exactly what became of each job.
#include "batch/batch_run.hpp"
#include "batch/run_job.hpp"
#include "image/png.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

namespace phong::batch {
namespace {

using testing::freshTempDir;
using testing::writeFile;

std::vector<std::string> objJobs(int n) {
    std::vector<std::string> lines;
    for (int i = 0; i < n; ++i)
        lines.push_back(
            R"({"mesh": "tri.obj", "size": "16x16", "material": {"texture": "t.png"}, "camera": {"eye": [)" +
            std::to_string(i + 1) + R"(, 2, 9]}, "output": "out/)" + std::to_string(i) + R"(.png"})");
    return lines;
}

TEST(Batch, EachMeshAndTextureIsReadOncePerRunByAllItsWorkers) {
    auto dir = freshTempDir("batch-cache");
    writeFile((dir / "tri.obj").string(), "v -1 0 0\nv 1 0 0\nv 0 2 0\nvt 0 0\nf 1/1 2/1 3/1\n");
    Image texel(2, 2);
    writePng(texel, (dir / "t.png").string());
    JobList list = readJobLines(objJobs(50), "<jobs>", dir.string());
    ASSERT_TRUE(list.errors.empty()) << list.errors.front();
    AssetCache assets;
    RunOptions options;
    options.workers = 2;
    Summary s = runJobs(list.jobs, assets, options);
    EXPECT_EQ(s.rendered, 50u);
    EXPECT_TRUE(s.ok());
    EXPECT_EQ(assets.loads(), 2u); // tri.obj and t.png, once each
    EXPECT_EQ(readPng((dir / "out" / "49.png").string()).width, 16);
}

TEST(Batch, ABrokenMeshIsReadOnceAndFailsEveryJobThatUsesIt) {
    auto dir = freshTempDir("batch-broken");
    writeFile((dir / "tri.obj").string(), "v 0 0 zero\n");
    Image texel(2, 2);
    writePng(texel, (dir / "t.png").string());
    JobList list = readJobLines(objJobs(6), "<jobs>", dir.string());
    ASSERT_TRUE(list.errors.empty());
    AssetCache assets;
    RunOptions options;
    options.workers = 2;
    Summary s = runJobs(list.jobs, assets, options);
    ASSERT_EQ(s.failures.size(), 6u);
    EXPECT_EQ(s.failures[0].message.rfind("<jobs>:1: " + (dir / "tri.obj").string() + ":1:", 0), 0u)
        << s.failures[0].message;
    EXPECT_EQ(s.failures[5].job->line, 6);
    EXPECT_EQ(s.exitCode(), 3);
    EXPECT_EQ(assets.loads(), 0u); // a failed load is not retried (and not counted as a load)
}

TEST(Batch, GatheredImagesAreTheBytesAWrittenRunWrites) {
    auto dir = freshTempDir("batch-gather");
    JobList list =
        readJobLines({R"({"mesh": "builtin:teapot", "size": "24x24", "aov": ["normal"], "output": "a.png"})"}, "<jobs>",
                     dir.string());
    ASSERT_EQ(list.jobs.size(), 1u);
    AssetCache assets;
    Worker worker(assets);
    std::vector<OutputFile> files = worker.render(list.jobs[0]);
    ASSERT_EQ(files.size(), 2u);
    EXPECT_EQ(files[0].path, (dir / "a.normal.png").string());
    EXPECT_EQ(files[1].path, (dir / "a.png").string());
    EXPECT_FALSE(std::filesystem::exists(dir / "a.png")); // render() writes nothing
    worker.run(list.jobs[0]);
    std::string written = testing::readFile((dir / "a.png").string());
    EXPECT_TRUE(written == std::string(files[1].png.begin(), files[1].png.end()));
    EXPECT_EQ(readPng((dir / "a.normal.png").string()).width, 24);
}

TEST(Batch, FailedJobsFileNameAndTemporariesOfDeadRuns) {
    EXPECT_EQ(failedJobsPath("a/jobs.jsonl"), "a/jobs.failed.jsonl");
    EXPECT_EQ(failedJobsPath("jobs.txt"), "jobs.txt.failed.jsonl");
    auto dir = freshTempDir("batch-stale");
    JobList list = readJobLines({R"({"mesh": "builtin:cube", "output": "x.png"})"}, "<jobs>", dir.string());
    writeFile((dir / "x.png.tmp.999999999.ab12").string(), "partial"); // no such process
    std::string mine = (dir / ("x.png.tmp." + std::to_string(getpid()) + ".cd34")).string();
    writeFile(mine, "in progress");
    writeFile((dir / "notes.tmp.1.txt").string(), "not ours");
    EXPECT_EQ(removeStaleTemporaries(list.jobs), 1u);
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png.tmp.999999999.ab12"));
    EXPECT_TRUE(std::filesystem::exists(mine)); // a running process's write is left alone
    EXPECT_TRUE(std::filesystem::exists(dir / "notes.tmp.1.txt"));
}

} // namespace
} // namespace phong::batch
