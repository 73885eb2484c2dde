// Per-term images (`render --aov`): diffuse + specular + ambient + emissive recombine into
// the rendered colour of either back end (within 8-bit rounding as PNGs, exactly as EXR
// floats), the gl and soft back ends' terms agree, vectors are unit length, the background is
// transparent, and unknown terms are usage errors.
#include "image/exr.hpp"
#include "image/png.hpp"
#include "shading/phong.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace phong::testing {
namespace {

const std::string kSceneGeometry = "builtin:teapot:6 --size 96x72 --eye 20,18,20 --mat-emissive 0.05,0.02,0";
const std::string kScene = kSceneGeometry + " --backend soft";
const char* kTerms[4] = {"diffuse", "specular", "ambient", "emissive"};
const char* kAll[11] = {"diffuse", "specular", "ambient", "emissive", "normal", "view",
                        "reflect", "ndotl",    "rdotv",   "depth",    "uv"};
const std::string kAllList = "diffuse,specular,ambient,emissive,normal,view,reflect,ndotl,rdotv,depth,uv";

void expectPngTermsSumToTheColour(const std::string& backend) {
    std::filesystem::path dir = freshTempDir("aov-png-" + backend);
    std::string out = (dir / "out.png").string();
    RunResult r = runPhong("render " + kSceneGeometry + " --backend " + backend +
                           " --aov diffuse,specular,ambient,emissive,normal -o " + out);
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

TEST(Aov, PngTermsSumToTheColourWithinRounding) { expectPngTermsSumToTheColour("soft"); }

TEST(Aov, GlPngTermsSumToTheGlColourWithinRounding) { expectPngTermsSumToTheColour("gl"); }

// Every term from both back ends, as PNGs: the same 2 LSB and PSNR bar as the colour images of
// backends_test.cpp, with the 0.1 % of outliers counted over the covered pixels rather than
// the whole image (the background is 0 in both and would dilute it).
void expectGlAndSoftTermsAgree(const std::string& shading) {
    std::filesystem::path dir = freshTempDir("aov-agree-" + shading);
    for (const char* backend : {"gl", "soft"}) {
        std::string out = (dir / (std::string(backend) + ".png")).string();
        RunResult r = runPhong("render " + kSceneGeometry + " --shading " + shading + " --backend " + backend +
                               " --aov " + kAllList + " -o " + out);
        ASSERT_EQ(r.exitCode, 0) << backend << ": " << r.err;
    }
    for (const char* term : kAll) {
        Image gl = readPng((dir / (std::string("gl.") + term + ".png")).string());
        Image soft = readPng((dir / (std::string("soft.") + term + ".png")).string());
        ASSERT_EQ(gl.width, soft.width);
        int covered = 0;
        for (int y = 0; y < soft.height; ++y)
            for (int x = 0; x < soft.width; ++x) covered += soft.at(x, y)[3] != 0;
        ASSERT_GT(covered, 1000) << term;
        Tolerance tol;
        tol.minFractionWithin = 1.0 - 0.001 * double(covered) / double(soft.width * soft.height);
        EXPECT_TRUE(imagesMatch(gl, soft, tol, "aov-gl-vs-soft-" + shading + "-" + term)) << shading << " " << term;
    }
}

TEST(Aov, GlAndSoftTermsAgreeInFragmentShading) { expectGlAndSoftTermsAgree("fragment"); }
TEST(Aov, GlAndSoftTermsAgreeInVertexShading) { expectGlAndSoftTermsAgree("vertex"); }
TEST(Aov, GlAndSoftTermsAgreeInFlatShading) { expectGlAndSoftTermsAgree("flat"); }
TEST(Aov, GlAndSoftTermsAgreeWithTexturingOnly) { expectGlAndSoftTermsAgree("none"); }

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
