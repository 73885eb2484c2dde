#include "image_expect.hpp"

#include "image/compare.hpp"
#include "image/png.hpp"

#include <cstdlib>
#include <sstream>

namespace phong::testing {

std::filesystem::path outputDir() {
    std::filesystem::path dir = std::filesystem::current_path() / "test-output";
    std::filesystem::create_directories(dir);
    return dir;
}

std::filesystem::path freshTempDir(const std::string& name) {
    // Under the build tree, not a fixed /tmp name: the suites of two checkouts run at once
    // would wipe each other's files. One folder per test, since ctest -j runs tests that share
    // a helper (and so a name) at the same time, and one's remove_all would take the other's.
    std::filesystem::path dir = std::filesystem::path(PHONG_TEST_TMP);
    if (const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info())
        dir /= std::string(test->test_suite_name()) + "." + test->name();
    dir /= name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

::testing::AssertionResult imagesMatch(const Image& actual, const Image& expected, const Tolerance& tol,
                                       const std::string& name) {
    if (actual.width != expected.width || actual.height != expected.height)
        return ::testing::AssertionFailure() << name << ": size " << actual.width << "x" << actual.height
                                             << " != expected " << expected.width << "x" << expected.height;
    Comparison c = compare(actual, expected);
    double within = c.fractionWithin(tol.lsb);
    if (c.psnr >= tol.minPsnr && within >= tol.minFractionWithin) return ::testing::AssertionSuccess();
    std::filesystem::path dir = outputDir();
    writePng(actual, (dir / (name + ".actual.png")).string());
    writePng(expected, (dir / (name + ".expected.png")).string());
    writePng(diffImage(actual, expected), (dir / (name + ".diff.png")).string());
    return ::testing::AssertionFailure() << name << ": PSNR " << c.psnr << " dB (min " << tol.minPsnr << "), "
                                         << within * 100.0 << "% of pixels within " << tol.lsb << " LSB (min "
                                         << tol.minFractionWithin * 100.0 << "%), max diff " << c.maxDiff
                                         << "; images in " << dir.string();
}

::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name, const Tolerance& tol) {
    std::string path = std::string(PHONG_GOLDEN_DIR) + "/" + name + ".png";
    const char* update = std::getenv("PHONG_UPDATE_GOLDEN");
    if (update && std::string(update) == "1") {
        std::filesystem::create_directories(PHONG_GOLDEN_DIR);
        writePng(actual, path);
        return ::testing::AssertionSuccess() << "updated " << path;
    }
    if (!std::filesystem::exists(path))
        return ::testing::AssertionFailure() << path << " is missing: run `make golden` and look at it";
    return imagesMatch(actual, readPng(path), tol, "golden-" + name);
}

} // namespace phong::testing
