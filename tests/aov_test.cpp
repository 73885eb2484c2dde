// Per-term images (`render --aov`): diffuse + specular + ambient + emissive recombine into
// the rendered colour (within 8-bit rounding as PNGs, exactly as EXR floats), vectors are unit
// length, the background is transparent, and unknown terms are usage errors.
#include "image/exr.hpp"
#include "image/png.hpp"
#include "shading/phong.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace phong::testing {
namespace {

const std::string kScene = "builtin:teapot:6 --backend soft --size 96x72 --eye 20,18,20 --mat-emissive 0.05,0.02,0";
const char* kTerms[4] = {"diffuse", "specular", "ambient", "emissive"};

TEST(Aov, PngTermsSumToTheColourWithinRounding) {
    std::filesystem::path dir = freshTempDir("aov-png");
    std::string out = (dir / "out.png").string();
    RunResult r = runPhong("render " + kScene + " --aov diffuse,specular,ambient,emissive,normal -o " + out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    Image colour = readPng(out);
    std::vector<Image> terms;
    for (const char* t : kTerms) terms.push_back(readPng((dir / (std::string("out.") + t + ".png")).string()));
    int checked = 0;
    for (int y = 0; y < colour.height; ++y)
        for (int x = 0; x < colour.width; ++x) {
            if (terms[0].at(x, y)[3] == 0) continue; // background
            for (int c = 0; c < 3; ++c) {
                int sum = 0;
                for (const Image& t : terms) sum += t.at(x, y)[c];
                if (colour.at(x, y)[c] == 255) continue; // clamped: the terms may sum past 1
                EXPECT_LE(std::abs(sum - colour.at(x, y)[c]), 2) << x << "," << y << " channel " << c; // 4 roundings
                ++checked;
            }
        }
    EXPECT_GT(checked, 1000);
}

TEST(Aov, ExrTermsAreTheColourExactlyAndVectorsAreUnit) {
    std::filesystem::path dir = freshTempDir("aov-exr");
    std::string out = (dir / "out.png").string();
    RunResult r = runPhong("render " + kScene + " --aov diffuse,specular,ambient,emissive,normal,view,reflect,depth "
                                                "--aov-format exr -o " + out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    Image colour = readPng(out);
    auto load = [&](const char* name) {
        int w = 0, h = 0;
        std::vector<float> f = readExr((dir / (std::string("out.") + name + ".exr")).string(), w, h);
        EXPECT_EQ(w, colour.width);
        EXPECT_EQ(h, colour.height);
        return f;
    };
    std::vector<std::vector<float>> terms;
    for (const char* t : kTerms) terms.push_back(load(t));
    std::vector<float> normal = load("normal"), view = load("view"), reflect = load("reflect"), depth = load("depth");
    int covered = 0;
    for (std::size_t i = 0; i < std::size_t(colour.width * colour.height); ++i) {
        if (terms[0][4 * i + 3] == 0.0f) {
            EXPECT_EQ(colour.pixels[4 * i], 26) << "the background is the clear colour";
            continue;
        }
        ++covered;
        for (std::size_t c = 0; c < 3; ++c) {
            // The fragment shader's order: diffuse + specular + ambient + emissive.
            float sum = terms[0][4 * i + c] + terms[1][4 * i + c] + terms[2][4 * i + c] + terms[3][4 * i + c];
            ASSERT_EQ(int(shading::toUnorm8(sum)), int(colour.pixels[4 * i + c])) << "pixel " << i;
        }
        for (const std::vector<float>* v : {&normal, &view, &reflect})
            EXPECT_NEAR(glm::length(glm::vec3((*v)[4 * i], (*v)[4 * i + 1], (*v)[4 * i + 2])), 1.0f, 1e-5f);
        EXPECT_GT(depth[4 * i], 0.0f);
        EXPECT_LT(depth[4 * i], 1.0f);
    }
    EXPECT_GT(covered, 1000);
}

TEST(Aov, UnknownTermOrFormatIsAUsageError) {
    RunResult bad = runPhong("render --aov diffuse,albedo -o /dev/null");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--aov"), std::string::npos) << bad.err;
    EXPECT_EQ(runPhong("render --aov depth --aov-format tiff -o /dev/null").exitCode, 2);
}

} // namespace
} // namespace phong::testing
