// The minimal GLES program of bench/baseline (the reference of every speed figure) draws what
// phong's gl back end draws: the same image on the scenes it can draw — byte for byte, since
// both run the same arithmetic on llvmpipe with the same mip chain — and says why it cannot
// draw the others.
#include "baseline/baseline_gles.hpp"
#include "cli/bench_suite.hpp"
#include "support/image_expect.hpp"

#include <phong/error.hpp>

#include <gtest/gtest.h>

namespace phong::testing {
namespace {

class BaselineImage : public ::testing::TestWithParam<const char*> {};

TEST_P(BaselineImage, EqualsTheGlBackEndsImage) {
    cli::SuiteScene s = cli::makeSuiteScene(GetParam(), 192, 108);
    ASSERT_FALSE(baseline::cannotDraw(s.scene, s.options)) << *baseline::cannotDraw(s.scene, s.options);
    Image base = baseline::makeBaselineRenderer()->render(s.scene, s.options);
    Image gl = makeGlRenderer()->render(s.scene, s.options);
    EXPECT_TRUE(imagesMatch(base, gl, Tolerance{99.0, 0, 1.0}, std::string("baseline-vs-gl-") + GetParam()));
}

// The chapter's teapot, texturing only, a magnified and a minified map, deep overdraw.
INSTANTIATE_TEST_SUITE_P(SuiteScenes, BaselineImage,
                         ::testing::Values("teapot", "teapot-none", "plane-magnified", "plane-minified", "overdraw-12"),
                         [](const auto& param) {
                             std::string name = param.param;
                             std::erase(name, '-');
                             return name;
                         });

TEST(Baseline, SaysWhyItCannotDrawScenesBeyondTheChaptersShader) {
    for (const char* name : {"teapot-vertex", "teapot-flat", "lights-8", "blinn", "maps"}) {
        cli::SuiteScene s = cli::makeSuiteScene(name, 32, 32);
        std::optional<std::string> why = baseline::cannotDraw(s.scene, s.options);
        ASSERT_TRUE(why) << name;
        EXPECT_FALSE(why->empty()) << name;
        EXPECT_THROW(baseline::makeBaselineRenderer()->render(s.scene, s.options), Error) << name;
    }
    cli::SuiteScene s = cli::makeSuiteScene("lights-8", 32, 32);
    EXPECT_NE(baseline::cannotDraw(s.scene, s.options)->find("8 lights"), std::string::npos);
}

} // namespace
} // namespace phong::testing
