// Output by name (README "Output formats"): -o out.jpg is a JPEG, out.exr an OpenEXR of the
// unclamped float colour, out.png with --bit-depth 16 a 16-bit PNG, `-o -` a PNG on stdout;
// any other name is exit 2 naming the accepted extensions, and nothing is written.
#include "image/compare.hpp"
#include "image/exr.hpp"
#include "image/png.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"
#include "support/test_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace phong::testing {
namespace {

namespace fs = std::filesystem;

const std::string kScene = "--backend soft --size 64x48 --eye 20,18,20";

std::string headerOf(const fs::path& path, std::size_t n) { return readFile(path.string()).substr(0, n); }

TEST(OutputFormats, JpegByExtensionIsAJpegOfTheRender) {
    fs::path dir = freshTempDir("out-jpeg");
    ASSERT_EQ(runPhong("render " + kScene + " -o " + (dir / "a.png").string()).exitCode, 0);
    RunResult r = runPhong("render " + kScene + " --quality 95 -o " + (dir / "a.JPG").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(headerOf(dir / "a.JPG", 3), "\xFF\xD8\xFF") << "a JPEG, not a PNG under a .jpg name";
    EXPECT_TRUE(imagesMatch(readJpeg((dir / "a.JPG").string()), readPng((dir / "a.png").string()),
                            Tolerance{30.0, 255, 0.0}, "out-jpeg"));
    RunResult low = runPhong("render " + kScene + " --quality 5 -o " + (dir / "low.jpeg").string());
    ASSERT_EQ(low.exitCode, 0) << low.err;
    EXPECT_LT(fs::file_size(dir / "low.jpeg"), fs::file_size(dir / "a.JPG")) << "--quality reaches the encoder";
}

TEST(OutputFormats, ExrKeepsTheUnclampedColourOfEitherBackEnd) {
    fs::path dir = freshTempDir("out-exr");
    // A bright light: the highlight's colour is above 1, which PNG clamps and EXR keeps.
    const std::string bright = " --size 64x48 --eye 20,18,20 --light-diffuse 2,2,2 ";
    for (const char* backend : {"soft", "gl"}) {
        std::string exr = (dir / (std::string(backend) + ".exr")).string(),
                    png = (dir / (std::string(backend) + ".png")).string();
        RunResult r = runPhong(std::string("render --backend ") + backend + bright + "-o " + exr);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        ASSERT_EQ(runPhong(std::string("render --backend ") + backend + bright + "-o " + png).exitCode, 0);
        int w = 0, h = 0;
        std::vector<float> rgba = readExr(exr, w, h);
        ASSERT_EQ(w, 64);
        ASSERT_EQ(h, 48);
        Image image = readPng(png);
        float brightest = 0.0f;
        int off = 0;
        for (std::size_t i = 0; i < rgba.size(); ++i) {
            brightest = std::max(brightest, rgba[i]);
            float clamped = std::clamp(rgba[i], 0.0f, 1.0f) * 255.0f;
            off += std::abs(clamped - float(image.pixels[i])) > 1.0f; // the PNG is the clamped EXR
        }
        EXPECT_GT(brightest, 1.5f) << backend << ": the EXR is not clamped";
        EXPECT_EQ(off, 0) << backend << ": samples more than 1 LSB from the PNG";
        EXPECT_NEAR(rgba[0], 0.1f, 1e-6f) << backend << ": the background is the clear colour";
    }
}

TEST(OutputFormats, SixteenBitPngHoldsMoreThanEightBits) {
    fs::path dir = freshTempDir("out-png16");
    std::string png16 = (dir / "deep.png").string();
    RunResult r = runPhong("render " + kScene + " --bit-depth 16 -o " + png16);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_EQ(runPhong("render " + kScene + " -o " + (dir / "a.png").string()).exitCode, 0);
    std::string bytes = readFile(png16);
    ASSERT_GT(bytes.size(), 25u);
    EXPECT_EQ(int(static_cast<unsigned char>(bytes[24])), 16) << "IHDR bit depth";
    // Read back (libpng strips to 8 bits): the same picture within the rounding step.
    EXPECT_TRUE(imagesMatch(readPng(png16), readPng((dir / "a.png").string()), Tolerance{45.0, 1, 0.0}, "out-png16"));
}

TEST(OutputFormats, DashWritesPngToStandardOutput) {
    fs::path dir = freshTempDir("out-stdout");
    RunResult r = runPhong("render " + kScene + " -o -");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_EQ(runPhong("render " + kScene + " -o " + (dir / "a.png").string()).exitCode, 0);
    EXPECT_EQ(r.out, readFile((dir / "a.png").string())) << "the same PNG bytes on stdout";
    EXPECT_FALSE(fs::exists("-")) << "no file named '-'";
    RunResult compare = runPhong("compare " + kScene + " -o -");
    ASSERT_EQ(compare.exitCode, 0) << compare.err;
    EXPECT_EQ(compare.out.substr(0, 8), "\x89PNG\r\n\x1A\n");
}

TEST(OutputFormats, OtherNamesAreUsageErrorsNamingTheAcceptedExtensions) {
    fs::path dir = freshTempDir("out-refused");
    for (const char* name : {"out", "out.tga", "out.png.bak"}) {
        RunResult r = runPhong("render " + kScene + " -o " + (dir / name).string());
        EXPECT_EQ(r.exitCode, 2) << name << ": " << r.err;
        EXPECT_NE(r.err.find(".png, .jpg, .jpeg, .exr"), std::string::npos) << r.err;
    }
    RunResult compare = runPhong("compare " + kScene + " -o " + (dir / "c.exr").string());
    EXPECT_EQ(compare.exitCode, 2) << compare.err;
    EXPECT_NE(compare.err.find("cannot write"), std::string::npos) << compare.err;
    EXPECT_TRUE(entries(dir).empty()) << "nothing written";
}

TEST(OutputFormats, OptionsTheFormatCannotUseAreUsageErrors) {
    struct Case {
        const char* args;
        const char* says;
    };
    for (Case c : {Case{"--quality 80 -o a.png", "--quality: applies to JPEG only"},
                   Case{"--quality 0 -o a.jpg", "--quality: expected 1..100"},
                   Case{"--bit-depth 16 -o a.jpg", "--bit-depth: applies to PNG only"},
                   Case{"--bit-depth 16 -o a.exr", "always 32-bit float"},
                   Case{"--bit-depth 12 -o a.png", "--bit-depth: expected 8|16"},
                   Case{"--aov-format exr -o a.png", "--aov-format: only with --aov"},
                   Case{"--aov diffuse -o -", "--aov: needs -o FILE"}}) {
        RunResult r = runPhong("render " + kScene + " " + c.args);
        EXPECT_EQ(r.exitCode, 2) << c.args << ": " << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
    }
}

} // namespace
} // namespace phong::testing
