// A new user's mistakes (issue 16): every one is exit 2 (or 3 for a file) with one line that
// names the option and says what to type — a suggestion for a typo, the value's shape, the
// option given twice, a range in words, builtin:NAME for a bare name, a folder called one —
// and combinations that cannot go together are refused instead of one being ignored.
#include "image/compare.hpp"
#include "image/png.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"
#include "support/test_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace phong::testing {
namespace {

namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& needle) { return text.find(needle) != std::string::npos; }

// Exit `code` with exactly one line on stderr containing every one of `needles`.
void expectRefused(const std::string& args, int code, std::initializer_list<const char*> needles) {
    RunResult r = runPhong(args);
    EXPECT_EQ(r.exitCode, code) << args << "\n" << r.err;
    for (const char* needle : needles) EXPECT_TRUE(has(r.err, needle)) << args << ": stderr was: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": stderr was: " << r.err;
    EXPECT_LT(r.err.size(), 300u) << "a short line: " << r.err;
}

TEST(Usability, UnknownOptionsAndCommandsSuggestTheNearestName) {
    expectRefused("render --sise 400x300", 2, {"unknown option --sise", "did you mean --size?"});
    expectRefused("render --shinyness 40", 2, {"did you mean --shininess?"});
    expectRefused("compare --wat shading", 2, {"did you mean --what?"});
    expectRefused("bench --backend soft --backends gl", 2, {"--backend", "did you mean --backends?"});
    expectRefused("rendr", 2, {"unknown command 'rendr'", "did you mean render?"});
}

TEST(Usability, ValueShapeRepeatsAndRangesAreSaidInWords) {
    expectRefused("render --eye 1 2 3", 2, {"--eye takes one value, X,Y,Z", "--eye 1,2,3"});
    expectRefused("render --light-diffuse 1 0.5 0.5", 2, {"R,G,B", "--light-diffuse 1,0.5,0.5"});
    expectRefused("render --shading vertex --shading none", 2, {"--shading: given twice ('vertex', then 'none')"});
    expectRefused("turntable --frames abc", 2, {"--frames: expected a number, got 'abc'"});
    RunResult frames = runPhong("view --frames -1");
    EXPECT_EQ(frames.exitCode, 2) << frames.err;
    EXPECT_TRUE(has(frames.err, "--frames: expected 0 (until the window is closed) to 1000000, got -1")) << frames.err;
    EXPECT_FALSE(has(frames.err, "1797693")) << "no 309-digit number: " << frames.err;
}

TEST(Usability, MeshNamesAndFoldersAreExplained) {
    fs::path dir = freshTempDir("usability-mesh");
    fs::create_directories(dir / "models");
    writeFile((dir / "models/box.obj").string(), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    expectRefused("render teapot -o " + (dir / "a.png").string(), 3,
                  {"teapot: no such file", "did you mean builtin:teapot?"});
    expectRefused("render " + (dir / "models").string() + " -o " + (dir / "a.png").string(), 3,
                  {"is a folder", "box.obj"});
    expectRefused("render " + (dir / "nothing.ply").string() + " -o " + (dir / "a.png").string(), 3, {"no such file"});
    EXPECT_FALSE(fs::exists(dir / "a.png"));
}

TEST(Usability, ConflictingOptionsAreRefusedNotIgnored) {
    fs::path dir = freshTempDir("usability-conflicts");
    std::string out = " -o " + (dir / "a.png").string();
    expectRefused("render builtin:sphere --scene " PHONG_SOURCE_DIR "/examples/chapter.json" + out, 2,
                  {"MESH 'builtin:sphere' and --scene"});
    expectRefused("compare --what shading --shading none" + out, 2, {"--shading", "leave --shading out"});
    expectRefused("compare --what lighting --shading none" + out, 2, {"--shading none", "needs a lit panel"});
    expectRefused("compare --what specular --specular blinn" + out, 2, {"--specular", "leave --specular out"});
    expectRefused("turntable --dither --frames 2 -o " + (dir / "f%d.png").string(), 2,
                  {"--dither: applies to GIF only"});
    EXPECT_TRUE(entries(dir).empty());
}

TEST(Usability, HelpCommandAndExitCodesInHelp) {
    RunResult help = runPhong("help render");
    EXPECT_EQ(help.exitCode, 0) << help.err;
    EXPECT_TRUE(has(help.out, "--shininess")) << help.out;
    EXPECT_TRUE(has(help.out, "Exit codes: 0 success; 2 bad usage")) << help.out;
    RunResult top = runPhong("help");
    EXPECT_EQ(top.exitCode, 0);
    EXPECT_TRUE(has(top.out, "turntable") && has(top.out, "Exit codes")) << top.out;
    RunResult probe = runPhong("probe --help");
    EXPECT_FALSE(has(probe.out, "--backend")) << "probe always uses the soft pipeline's rules";
    EXPECT_FALSE(has(probe.out, "--threads"));
    EXPECT_TRUE(has(probe.out, "--pixel"));
    RunResult bench = runPhong("bench --help");
    EXPECT_FALSE(has(bench.out, "--backend ")) << "bench times --backends";
}

TEST(Usability, DoctorNamesEveryLibraryAndSaysHowToFixWhatFails) {
    RunResult r = runPhong("doctor");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* line : {"giflib: 5.", "OpenEXR: 3.", "FreeType: 2.", "GLFW: 3.", "Dear ImGui: 1.", "[display]",
                             "phong view: ", "ffmpeg: ", "[problems]"})
        EXPECT_TRUE(has(r.out, line)) << line << "\n" << r.out;
    // Without a display and without ffmpeg on PATH, each is a problem with its fix.
    std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
    ::setenv("PATH", "/nonexistent", 1);
    std::string display = std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "";
    ::unsetenv("DISPLAY");
    RunResult json = runPhong("doctor --json");
    ::setenv("PATH", path.c_str(), 1);
    if (!display.empty()) ::setenv("DISPLAY", display.c_str(), 1);
    ASSERT_EQ(json.exitCode, 0) << json.err;
    EXPECT_EQ(json.out.front(), '{') << json.out;
    for (const char* key : {"\"egl\": {", "\"libraries\": {", "\"giflib\": \"5.", "\"problems\": [",
                            "apt-get install ffmpeg", "xvfb-run -a phong view"})
        EXPECT_TRUE(has(json.out, key)) << key << "\n" << json.out;
}

} // namespace
} // namespace phong::testing
