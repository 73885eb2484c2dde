// The command line as a user meets it: help, version, exit codes and one-line errors that
// name the flag (DESIGN.md §3), and output files that are never partial or clobbered.
#include "image/png.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace phong::testing {
namespace {

int lineCount(const std::string& text) { return int(std::count(text.begin(), text.end(), '\n')); }

// Exit 2 with exactly one line on stderr containing `needle`.
void expectUsageError(const std::string& args, const std::string& needle) {
    RunResult r = runPhong(args);
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << ": stderr was: " << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << args << ": stderr was: " << r.err;
}

TEST(Cli, HelpAndVersionExitZero) {
    RunResult help = runPhong("--help");
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("render"), std::string::npos);
    RunResult renderHelp = runPhong("render --help");
    EXPECT_EQ(renderHelp.exitCode, 0);
    for (const char* flag : {"--size", "--eye", "--light-dir", "--shininess", "--shading", "--texture", "--backend"})
        EXPECT_NE(renderHelp.out.find(flag), std::string::npos) << flag;
    RunResult version = runPhong("--version");
    EXPECT_EQ(version.exitCode, 0);
    EXPECT_NE(version.out.find("phong "), std::string::npos);
}

TEST(Cli, BadUsageNamesTheFlag) {
    expectUsageError("render --size 0x10", "--size");
    expectUsageError("render --size big", "--size");
    expectUsageError("render --shading gouraud", "fragment|vertex|none|flat");
    expectUsageError("render --backend vulkan", "auto|gl|soft");
    expectUsageError("render --shininess 0", "--shininess");
    expectUsageError("render --shininess abc", "--shininess");
    expectUsageError("render --light-dir 0,0,0", "--light-dir");
    expectUsageError("render --light-dir 1,2", "--light-dir");
    expectUsageError("render --mat-diffuse -1,0,0", "--mat-diffuse");
    expectUsageError("render --eye 0,10,0", "--up");
    expectUsageError("render --near 10 --far 5", "--far");
    expectUsageError("render --fovy 200", "--fovy");
    expectUsageError("render --background 2,0,0", "--background");
    expectUsageError("render --no-such-flag", "--no-such-flag");
    expectUsageError("render builtin:dragon", "builtin:dragon");
    expectUsageError("frobnicate", "frobnicate");
}

TEST(Cli, BadInputFileIsExitThreeWithFileAndLine) {
    auto dir = freshTempDir("cli-bad-input");
    RunResult missing = runPhong("render " + (dir / "nope.obj").string() + " -o " + (dir / "o.png").string());
    EXPECT_EQ(missing.exitCode, 3) << missing.err;
    EXPECT_NE(missing.err.find("nope.obj"), std::string::npos) << missing.err;
    std::string obj = (dir / "bad.obj").string();
    writeFile(obj, "v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n");
    RunResult bad = runPhong("render " + obj + " -o " + (dir / "o.png").string());
    EXPECT_EQ(bad.exitCode, 3) << bad.err;
    EXPECT_NE(bad.err.find("bad.obj:3:"), std::string::npos) << bad.err;
    EXPECT_EQ(lineCount(bad.err), 1) << bad.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "o.png"));
    RunResult badTexture = runPhong("render --texture " + obj + " -o " + (dir / "o.png").string());
    EXPECT_EQ(badTexture.exitCode, 3) << badTexture.err;
}

TEST(Cli, RenderWritesThePngAtTheRequestedSize) {
    auto dir = freshTempDir("cli-render");
    std::string out = (dir / "teapot.png").string();
    for (const char* backend : {"gl", "soft"}) {
        RunResult r = runPhong(std::string("render --backend ") + backend + " --size 96x64 -o " + out);
        ASSERT_EQ(r.exitCode, 0) << backend << ": " << r.err;
        Image image = readPng(out);
        EXPECT_EQ(image.width, 96);
        EXPECT_EQ(image.height, 64);
        std::filesystem::remove(out);
    }
}

TEST(Cli, FailedWriteLeavesTheExistingFileUntouched) {
    auto dir = freshTempDir("cli-unwritable");
    // The target's folder is a regular file: no temporary can be made beside the target.
    std::string blocker = (dir / "file").string();
    writeFile(blocker, "not a folder");
    RunResult r = runPhong("render --size 32x32 -o " + blocker + "/out.png");
    EXPECT_EQ(r.exitCode, 4) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_EQ(readFile(blocker), "not a folder");
    // A target that is a folder: rename fails, the folder and its contents stay.
    std::filesystem::create_directories(dir / "target.png");
    writeFile((dir / "target.png" / "keep").string(), "keep");
    RunResult folder = runPhong("render --size 32x32 -o " + (dir / "target.png").string());
    EXPECT_EQ(folder.exitCode, 4) << folder.err;
    EXPECT_EQ(readFile((dir / "target.png" / "keep").string()), "keep");
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << "temporary left: " << entry.path();
}

TEST(Cli, BadUsageWritesNoOutput) {
    auto dir = freshTempDir("cli-no-output");
    std::string out = (dir / "good.png").string();
    writeFile(out, "previous contents");
    RunResult r = runPhong("render --shininess -3 -o " + out);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(readFile(out), "previous contents");
}

} // namespace
} // namespace phong::testing
