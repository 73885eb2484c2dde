// `phong turntable`: frame k is the render with the camera turned by 60°·k/F about the up axis
// through `at` (the chapter sample's 60°/s); a GIF holds every frame at the render's size and
// loops; MP4 goes through ffmpeg when installed and fails clearly (exit 4) when it is not.
#include "cli/commands.hpp"
#include "image/compare.hpp"
#include "image/gif.hpp"
#include "image/png.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"
#include "support/scenes.hpp"
#include "support/test_files.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include <cstdio>
#include <cstdlib>

namespace phong::testing {
namespace {

const std::string kScene = "builtin:teapot:6 --backend soft --size 48x36 --eye 20,18,20";

// The angle about +y from a to b, degrees.
float degreesAboutY(glm::vec3 a, glm::vec3 b) {
    float turn = std::atan2(a.z, a.x) - std::atan2(b.z, b.x); // rotating x toward −z is positive about +y
    return glm::degrees(std::remainder(turn, 2.0f * glm::pi<float>()));
}

TEST(Turntable, FrameKTurnsTheEyeBySixtyDegreesPerSecond) {
    Camera c; // the chapter's: eye (30,30,30), at the origin, up +y
    for (int k : {0, 1, 3, 9}) {
        Camera turned = cli::turntableCamera(c, k, 12.0);
        EXPECT_NEAR(degreesAboutY(c.eye, turned.eye), 60.0f * float(k) / 12.0f, 1e-3f) << k;
        EXPECT_NEAR(turned.eye.y, c.eye.y, 1e-4f);   // about the up axis: height kept
        EXPECT_NEAR(glm::length(turned.eye - turned.at), glm::length(c.eye - c.at), 1e-3f);
        EXPECT_EQ(turned.at, c.at);
    }
}

cli::SceneOptions sceneOptions() {
    cli::SceneOptions o;
    o.mesh = "builtin:teapot:6";
    o.size = "48x36";
    o.eye = "20,18,20";
    return o;
}

TEST(Turntable, PngFramesAreRendersOfTheTurnedCamera) {
    std::filesystem::path dir = freshTempDir("turntable-png");
    RunResult r = runPhong("turntable " + kScene + " --frames 4 --fps 6 -o " + (dir / "frame_%02d.png").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("4/4"), std::string::npos) << "progress lines: " << r.err;
    Scene scene = cli::buildScene(sceneOptions());
    RenderOptions options = cli::buildRenderOptions(sceneOptions());
    const Camera start = scene.camera;
    for (int k = 0; k < 4; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%02d.png", k);
        scene.camera = cli::turntableCamera(start, k, 6.0);
        EXPECT_TRUE(imagesMatch(readPng((dir / name).string()), softRenderer().render(scene, options),
                                Tolerance{99.0, 0, 1.0}, std::string("turntable-") + name));
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "frame_04.png"));
}

TEST(Turntable, GifHasEveryFrameAtTheRenderSizeAndLoops) {
    std::filesystem::path dir = freshTempDir("turntable-gif");
    std::string gif = (dir / "spin.gif").string();
    ASSERT_EQ(runPhong("turntable " + kScene + " --frames 5 --fps 10 -o " + gif).exitCode, 0);
    ASSERT_EQ(runPhong("turntable " + kScene + " --frames 5 --fps 10 -o " + (dir / "f%d.png").string()).exitCode, 0);
    GifAnimation a = readGif(gif);
    EXPECT_EQ(a.width, 48);
    EXPECT_EQ(a.height, 36);
    ASSERT_EQ(a.frames.size(), 5u);
    EXPECT_TRUE(a.loops);
    for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(a.delays[std::size_t(k)], 10); // centiseconds: 1/10 s
        // The animation's own palette (median cut) is never as coarse as half of a 6-level cube's step.
        Comparison c = compare(a.frames[std::size_t(k)], readPng((dir / ("f" + std::to_string(k) + ".png")).string()));
        EXPECT_LE(c.maxDiff, 26) << "frame " << k;
    }
    EXPECT_EQ(entries(dir).size(), 6u) << "a temporary was left behind";
}

// The palette is made for the animation (median cut): the bricks keep their reds instead of
// the 6×6×6 cube's green and yellow speckles (33.6 dB for this scene), and the delay GIF can
// store for 12 fps (8 cs = 12.5 fps) is said, not silently rounded.
TEST(Turntable, GifPaletteIsTheAnimationsOwnAndTheStoredRateIsSaid) {
    std::filesystem::path dir = freshTempDir("turntable-palette");
    const std::string scene = "--backend soft --size 160x120 --eye 20,18,20 --frames 3 --fps 12 ";
    RunResult r = runPhong("turntable " + scene + "-o " + (dir / "a.gif").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("written as 8 cs per frame, i.e. 12.5 fps"), std::string::npos) << r.err;
    RunResult d = runPhong("turntable " + scene + "--dither -o " + (dir / "d.gif").string());
    ASSERT_EQ(d.exitCode, 0) << d.err;
    ASSERT_EQ(runPhong("render --backend soft --size 160x120 --eye 20,18,20 -o " + (dir / "f0.png").string()).exitCode,
              0);
    Image frame0 = readPng((dir / "f0.png").string());
    GifAnimation plain = readGif((dir / "a.gif").string()), dithered = readGif((dir / "d.gif").string());
    ASSERT_EQ(plain.frames.size(), 3u);
    EXPECT_EQ(plain.delays[0], 8);
    double psnr = compare(plain.frames[0], frame0).psnr;
    EXPECT_GE(psnr, 45.0) << "the animation's own 256 colours (52.7 dB; the cube gave 33.6)";
    EXPECT_GE(compare(dithered.frames[0], frame0).psnr, 40.0) << "dithering adds noise, not posterisation";
    EXPECT_NE(compare(dithered.frames[0], plain.frames[0]).maxDiff, 0) << "--dither changes the pixels";
    RunResult ten =
        runPhong("turntable --backend soft --size 32x24 --frames 1 --fps 10 -o " + (dir / "b.gif").string());
    EXPECT_EQ(ten.err.find("cs per frame"), std::string::npos) << "10 fps is stored exactly: " << ten.err;
}

TEST(Turntable, Mp4WithoutFfmpegIsABackendError) {
    std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
    setenv("PATH", "/nonexistent", 1); // the child shell is /bin/sh by its full path
    RunResult r = runPhong("turntable " + kScene + " --frames 2 -o " + (freshTempDir("turntable-nompeg") / "a.mp4").string());
    setenv("PATH", path.c_str(), 1);
    EXPECT_EQ(r.exitCode, 4);
    EXPECT_NE(r.err.find("ffmpeg"), std::string::npos) << r.err;
}

bool onPath(const std::string& program) { return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0; }

TEST(Turntable, Mp4HasEveryFrameWhenFfmpegIsInstalled) {
    if (!onPath("ffmpeg") || !onPath("ffprobe")) GTEST_SKIP() << "ffmpeg/ffprobe are not installed: MP4 output untested";
    std::filesystem::path dir = freshTempDir("turntable-mp4");
    std::string mp4 = (dir / "spin.mp4").string();
    RunResult r = runPhong("turntable " + kScene + " --frames 6 --fps 12 -o " + mp4);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::string info = (dir / "info.txt").string();
    std::system(("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height "
                 "-of csv=p=0 " + mp4 + " >" + info).c_str());
    EXPECT_EQ(readFile(info).substr(0, 8), "48,36,6\n");
}

TEST(Turntable, BadOutputAndCountsAreUsageErrors) {
    EXPECT_EQ(runPhong("turntable --frames 2 -o out.avi").exitCode, 2);
    EXPECT_EQ(runPhong("turntable --frames 2 -o frame_%s.png").exitCode, 2);
    EXPECT_EQ(runPhong("turntable --frames 0 -o out.gif").exitCode, 2);
    EXPECT_EQ(runPhong("turntable --fps -1 -o out.gif").exitCode, 2);
}

} // namespace
} // namespace phong::testing
