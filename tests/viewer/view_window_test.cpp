// `phong view` under Xvfb: its --screenshot of a few frames must be the picture the headless
// gl back end renders of the same scene and size (the panel is not in it), with either back
// end drawing the window; and with no display it must fail in one line that points to
// `phong render`. Needs xvfb-run (scripts/install-deps.sh --web); skips without it.
#include "image/compare.hpp"
#include "image/png.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>
#include <string>

namespace phong::testing {
namespace {

bool contains(const std::string& text, const std::string& needle) { return text.find(needle) != std::string::npos; }

bool haveXvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// Renders `args` headless with gl and through the viewer (+ `viewArgs`); returns the PSNR.
double viewAgainstRender(const std::string& name, const std::string& args, const std::string& viewArgs = "") {
    std::filesystem::path dir = freshTempDir("view_" + name);
    std::string shot = (dir / "view.png").string(), ref = (dir / "render.png").string();
    RunResult render = runPhong("render --backend gl " + args + " -o '" + ref + "'");
    EXPECT_EQ(render.exitCode, 0) << render.err;
    std::string view = "view " + args + " " + viewArgs + " --frames 3 --screenshot '" + shot + "'";
    // xvfb-run runs the binary itself: runPhong's prefix is the binary's path.
    std::string command = "xvfb-run -a -s '-screen 0 1280x720x24' " PHONG_BINARY " " + view + " 2>&1";
    int status = std::system(command.c_str());
    EXPECT_EQ(status, 0) << command;
    if (render.exitCode != 0 || status != 0) return 0.0;
    Image a = readPng(shot), b = readPng(ref);
    EXPECT_TRUE(imagesMatch(a, b, Tolerance{40.0, 255, 0.0}, "view_" + name));
    return compare(a, b).psnr;
}

TEST(ViewWindow, ScreenshotEqualsHeadlessGlRender) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is missing: scripts/install-deps.sh --web installs it";
    EXPECT_GE(viewAgainstRender("gl", "--size 256x256"), 40.0);
}

TEST(ViewWindow, SoftBackendDrawnAsTextureEqualsHeadlessGlRender) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is missing: scripts/install-deps.sh --web installs it";
    // A non-square size and a changed model catch a flipped or stretched copy of the image.
    EXPECT_GE(viewAgainstRender("soft", "--size 200x120 --shininess 20 --light-dir -1,1,0.5", "--backend soft"), 40.0);
}

TEST(ViewWindow, NoDisplayIsOneLineSuggestingRender) {
    // Whatever display the test itself has, the viewer gets none.
    std::string command = "env -u DISPLAY -u WAYLAND_DISPLAY " PHONG_BINARY " view --frames 1 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string out;
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
    int status = pclose(pipe);
    EXPECT_EQ(WEXITSTATUS(status), 4) << out;
    EXPECT_NE(out.find("phong render"), std::string::npos) << out;
    EXPECT_EQ(out.find('\n'), out.size() - 1) << "one line: " << out;
}

TEST(ViewWindow, ScreenshotWithoutFramesIsAUsageError) {
    RunResult r = runPhong("view --screenshot x.png");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("--screenshot"), std::string::npos) << r.err;
}

// `view --backend auto` follows render's rule (gl only on a hardware GPU, else soft: llvmpipe
// here), and -v says what it chose, as render's -v does.
TEST(ViewWindow, AutoFollowsRendersRuleAndVerboseSaysSo) {
    if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is missing";
    RunResult doctor = runPhong("doctor");
    std::string expected = contains(doctor.out, "auto chooses: soft") ? "soft: auto chose" : "gl: auto chose";
    std::filesystem::path dir = freshTempDir("view_verbose");
    std::string command = "xvfb-run -a -s '-screen 0 640x480x24' " PHONG_BINARY " view -v --size 64x48 --frames 1 2>" +
                          (dir / "err.txt").string();
    ASSERT_EQ(std::system(command.c_str()), 0) << readFile((dir / "err.txt").string());
    EXPECT_TRUE(contains(readFile((dir / "err.txt").string()), expected)) << readFile((dir / "err.txt").string());
}

} // namespace
} // namespace phong::testing
