// The asset cache's bound: a run over more distinct meshes than fit keeps the cache within its
// bytes, frees what it drops, renders what an unbounded cache renders, and evicts the least
// recently used; and --resume renders again an output that is not a whole PNG.
#include "batch/batch_run.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace phong::batch {
namespace {

using testing::freshTempDir;
using testing::readFile;
using testing::writeFile;

constexpr int kMeshes = 12;

// A grid of n×n quads, lifted by `k` so that every file is a different mesh of the same size.
std::string gridObj(int n, int k) {
    std::string text;
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x)
            text += "v " + std::to_string(x - n / 2) + " " + std::to_string(y - n / 2) + " " +
                    std::to_string((x * y + k) % 3) + "\n";
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            int a = y * (n + 1) + x + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
            text += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " " +
                    std::to_string(d) + "\n";
        }
    return text;
}

// Job i renders mesh i % kMeshes: every mesh is met twice, a whole cycle apart.
std::vector<std::string> cyclingJobs(int n, const std::string& out) {
    std::vector<std::string> lines;
    for (int i = 0; i < n; ++i)
        lines.push_back(R"({"mesh": "m)" + std::to_string(i % kMeshes) + R"(.obj", "size": "24x24", "output": ")" +
                        out + "/" + std::to_string(i) + R"(.png"})");
    return lines;
}

std::filesystem::path meshFolder(const std::string& name) {
    auto dir = freshTempDir(name);
    for (int k = 0; k < kMeshes; ++k) writeFile((dir / ("m" + std::to_string(k) + ".obj")).string(), gridObj(8, k));
    return dir;
}

// What one of the meshes costs in the cache (each costs the same).
std::size_t oneMeshBytes(const std::filesystem::path& dir) {
    AssetCache probe;
    probe.mesh((dir / "m0.obj").string());
    return probe.bytes();
}

TEST(CacheBound, ARunOverMoreMeshesThanFitStaysWithinTheBoundAndRendersTheSame) {
    auto dir = meshFolder("cache-bound");
    std::size_t budget = oneMeshBytes(dir) * 7 / 2; // three meshes fit, not four
    JobList bounded = readJobLines(cyclingJobs(2 * kMeshes, "small"), "<jobs>", dir.string());
    JobList unbounded = readJobLines(cyclingJobs(2 * kMeshes, "big"), "<jobs>", dir.string());
    ASSERT_TRUE(bounded.errors.empty()) << bounded.errors.front();

    AssetCache small(LoadOptions{}, AssetCache::Mode::Load, budget), big;
    RunOptions options;
    options.workers = 2;
    std::size_t most = 0;
    options.onProgress = [&](const Progress&) { most = std::max(most, small.bytes()); };
    Summary s = runJobs(bounded.jobs, small, options);
    options.onProgress = {};
    ASSERT_TRUE(s.ok()) << (s.failures.empty() ? "" : s.failures[0].message);
    ASSERT_TRUE(runJobs(unbounded.jobs, big, options).ok());

    EXPECT_LE(most, budget);
    EXPECT_LE(small.peakBytes(), budget);
    EXPECT_EQ(small.loads(), std::size_t(2 * kMeshes)); // a cycle of 12 through room for 3: no hits
    EXPECT_GE(small.evictions(), std::size_t(2 * kMeshes - 3));
    EXPECT_EQ(big.loads(), std::size_t(kMeshes)); // the default bound holds them all: each read once
    EXPECT_EQ(big.evictions(), 0u);
    for (int i = 0; i < 2 * kMeshes; ++i) {
        std::string name = std::to_string(i) + ".png";
        EXPECT_TRUE(readFile((dir / "small" / name).string()) == readFile((dir / "big" / name).string())) << name;
    }
}

TEST(CacheBound, TheLeastRecentlyUsedGoesFirstAndWhatItDropsIsFreed) {
    auto dir = meshFolder("cache-lru");
    auto path = [&](int k) { return (dir / ("m" + std::to_string(k) + ".obj")).string(); };
    AssetCache cache(LoadOptions{}, AssetCache::Mode::Load, oneMeshBytes(dir) * 5 / 2); // room for two
    std::weak_ptr<const LoadedAsset> first = cache.mesh(path(1));
    std::shared_ptr<const LoadedAsset> held = cache.mesh(path(0));
    cache.mesh(path(1)); // 1 is now the most recent: 0 goes when 2 comes
    cache.mesh(path(2));
    EXPECT_EQ(cache.loads(), 3u);
    cache.mesh(path(1)); // still cached
    EXPECT_EQ(cache.loads(), 3u);
    cache.mesh(path(0)); // dropped: read again (and 2 goes)
    EXPECT_EQ(cache.loads(), 4u);
    EXPECT_EQ(cache.evictions(), 2u);
    EXPECT_FALSE(held->objects.empty()); // a dropped asset lives on while someone holds it
    cache.setBudget(0);                  // drops everything
    EXPECT_EQ(cache.bytes(), 0u);
    EXPECT_TRUE(first.expired()); // and, held by nobody, it is freed
}

TEST(CacheBound, ResumeRendersAgainAnOutputThatIsNotAWholePng) {
    auto dir = meshFolder("cache-resume");
    JobList list = readJobLines(cyclingJobs(3, "out"), "<jobs>", dir.string());
    RunOptions options;
    options.workers = 1;
    AssetCache assets;
    ASSERT_TRUE(runJobs(list.jobs, assets, options).ok());
    std::string whole = readFile((dir / "out" / "1.png").string());
    ASSERT_TRUE(outputComplete((dir / "out" / "1.png").string()));
    writeFile((dir / "out" / "1.png").string(), whole.substr(0, whole.size() / 2)); // as an OS crash may leave it
    EXPECT_FALSE(outputComplete((dir / "out" / "1.png").string()));
    EXPECT_FALSE(outputComplete((dir / "out" / "absent.png").string()));
    options.resume = true;
    Summary s = runJobs(list.jobs, assets, options);
    EXPECT_EQ(s.rendered, 1u);
    EXPECT_EQ(s.skipped, 2u);
    EXPECT_TRUE(readFile((dir / "out" / "1.png").string()) == whole);
}

} // namespace
} // namespace phong::batch
