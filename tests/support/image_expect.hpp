// Test support: compare a rendered image with an expected one and, on failure, write the
// actual image and a diff heat map to build/test-output/ so that a person can look.
#pragma once

#include <phong/image.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace phong::testing {

struct Tolerance {
    double minPsnr = 45.0;          // dB
    int lsb = 2;                    // per channel
    double minFractionWithin = 0.999; // of pixels within `lsb`
};

// Where failing tests write their images: <build>/test-output/, created on demand.
std::filesystem::path outputDir();

// A fresh empty directory for one test: test-tmp/SUITE.TEST/NAME in the build tree.
std::filesystem::path freshTempDir(const std::string& name);

// EXPECTs that `actual` matches `expected` within `tol`; on failure writes
// test-output/<name>.actual.png, <name>.expected.png and <name>.diff.png.
::testing::AssertionResult imagesMatch(const Image& actual, const Image& expected, const Tolerance& tol,
                                       const std::string& name);

// Golden images in tests/golden/NAME.png. With PHONG_UPDATE_GOLDEN=1 in the environment the
// golden file is rewritten from `actual` instead (`make golden`).
::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name, const Tolerance& tol);

} // namespace phong::testing
