// `phong render --scene FILE.json`: the file's scene, size and background, with every
// option given on the command line laid over it; schema errors name the JSON pointer.
#include "image/compare.hpp"
#include "image/png.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"

#include <gtest/gtest.h>

namespace phong::testing {
namespace {

std::string chapterJson() { return std::string(PHONG_SOURCE_DIR) + "/examples/chapter.json"; }

TEST(SceneCli, TheChaptersSceneFileRendersTheDefaultScene) {
    auto dir = freshTempDir("scene-cli-chapter");
    std::string fromFile = (dir / "file.png").string(), fromFlags = (dir / "flags.png").string();
    RunResult a = runPhong("render --backend soft --scene " + chapterJson() + " -o " + fromFile);
    ASSERT_EQ(a.exitCode, 0) << a.err;
    RunResult b = runPhong("render --backend soft builtin:teapot -o " + fromFlags);
    ASSERT_EQ(b.exitCode, 0) << b.err;
    Image file = readPng(fromFile), flags = readPng(fromFlags);
    EXPECT_EQ(file.width, 800); // the file's "size"
    EXPECT_EQ(file.height, 600);
    EXPECT_EQ(compare(file, flags).maxDiff, 0);
}

TEST(SceneCli, OptionsGivenOverrideTheFile) {
    auto dir = freshTempDir("scene-cli-override");
    std::string scene = (dir / "s.json").string();
    writeFile(scene, R"({"size": "64x48", "background": [1, 0, 0],
                         "camera": {"eye": [0, 0, 40], "at": [0, 0, 0]},
                         "objects": [{"mesh": "builtin:sphere"}]})");
    std::string out = (dir / "o.png").string();
    RunResult fileOnly = runPhong("render --backend soft --scene " + scene + " -o " + out);
    ASSERT_EQ(fileOnly.exitCode, 0) << fileOnly.err;
    Image a = readPng(out);
    EXPECT_EQ(a.width, 64);
    EXPECT_EQ(a.at(0, 0)[0], 255); // the file's red background
    EXPECT_EQ(a.at(0, 0)[1], 0);
    RunResult overridden =
        runPhong("render --backend soft --scene " + scene + " --size 32x32 --background 0,0,1 -o " + out);
    ASSERT_EQ(overridden.exitCode, 0) << overridden.err;
    Image b = readPng(out);
    EXPECT_EQ(b.width, 32);
    EXPECT_EQ(b.at(0, 0)[0], 0);
    EXPECT_EQ(b.at(0, 0)[2], 255);
    EXPECT_GT(b.at(16, 16)[0], 40); // the sphere, lit, fills the middle
}

TEST(SceneCli, SchemaViolationIsExitThreeNamingThePointer) {
    auto dir = freshTempDir("scene-cli-bad");
    std::string scene = (dir / "bad.json").string();
    writeFile(scene, R"({"objects": [{"mesh": "builtin:cube", "material": {"shininess": "shiny"}}]})");
    RunResult r = runPhong("render --scene " + scene + " -o " + (dir / "o.png").string());
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("/objects/0/material/shininess"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "o.png"));
}

} // namespace
} // namespace phong::testing
