// soft vs gl: the same scene through both back ends agrees — ≥ 99.9 % of pixels within
// 2 LSB per channel and PSNR ≥ 45 dB — over built-ins and generated OBJ meshes, every
// shading mode, magnified and minified textures, and sizes that are not tile multiples.
// A failing comparison writes test-output/<name>.{actual,expected,diff}.png.
#include "cli/bench_suite.hpp"
#include "image/png.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace phong::testing {
namespace {

struct Case {
    std::string name;
    Scene scene;
    RenderOptions options;
};

RenderOptions sized(int w, int h, Shading shading = Shading::Fragment) {
    RenderOptions o;
    o.width = w;
    o.height = h;
    o.shading = shading;
    return o;
}

void expectBackendsAgree(const Case& c) {
    Image gl = glRenderer().render(c.scene, c.options);
    Image soft = softRenderer().render(c.scene, c.options);
    EXPECT_TRUE(imagesMatch(soft, gl, Tolerance{}, "soft-vs-gl-" + c.name));
}

TEST(BackendsAgree, ChaptersTeapotInEveryShadingMode) {
    const char* names[] = {"fragment", "vertex", "none", "flat"};
    for (int mode = 0; mode < 4; ++mode)
        expectBackendsAgree({std::string("teapot-") + names[mode], chapterScene(), sized(256, 256, Shading(mode))});
}

TEST(BackendsAgree, SizesThatAreNotTileMultiples) {
    expectBackendsAgree({"sphere-97x61", builtinScene("sphere"), sized(97, 61)});
    expectBackendsAgree({"teapot-333x177", chapterScene(), sized(333, 177)});
}

TEST(BackendsAgree, MagnifiedTextureCloseUp) {
    Case c{"cube-closeup", builtinScene("cube"), sized(200, 150)};
    c.scene.camera.eye = glm::vec3(6, 7, 14); // inside 5 units of the front face: texels span pixels
    c.scene.camera.near = 1.0f;
    expectBackendsAgree(c);
}

TEST(BackendsAgree, MinifiedTextureAtGrazingAngle) {
    Case c{"plane-grazing", builtinScene("plane"), sized(256, 160)};
    c.scene.camera.eye = glm::vec3(0, 2, 60);
    c.scene.camera.at = glm::vec3(0, 0, -20);
    c.scene.camera.near = 1.0f;
    expectBackendsAgree(c);
}

TEST(BackendsAgree, PointAndSpotLightsWithShinySurface) {
    Case c{"sphere-point-spot", builtinScene("sphere"), sized(160, 160)};
    Light point;
    point.type = LightType::Point;
    point.position = glm::vec3(20, 25, 15);
    point.attenuation = glm::vec3(1.0f, 0.01f, 0.0005f);
    Light spot;
    spot.type = LightType::Spot;
    spot.position = glm::vec3(-5, 30, 5);
    spot.spotDirection = glm::vec3(0.2f, -1, -0.1f);
    spot.cosInner = std::cos(glm::radians(10.0f));
    spot.cosOuter = std::cos(glm::radians(20.0f));
    spot.diffuse = glm::vec3(0.3f, 0.6f, 0.9f);
    c.scene.lights = {point, spot};
    for (Object& o : c.scene.objects) o.material.shininess = 40.0f;
    expectBackendsAgree(c);
}

TEST(BackendsAgree, CullingAndTwoSided) {
    Case back{"teapot-cull-back", chapterScene(), sized(128, 128)};
    back.options.cull = Cull::Back;
    expectBackendsAgree(back);
    Case front{"teapot-cull-front-two-sided", chapterScene(), sized(128, 128)};
    front.options.cull = Cull::Front;
    front.options.twoSided = true;
    expectBackendsAgree(front);
}

// A torus written as OBJ + MTL + PNG by the test itself, loaded as a user's file.
std::string writeTorusObj(const std::filesystem::path& dir) {
    const int rings = 24, sides = 12;
    std::string obj = "mtllib torus.mtl\nusemtl stripes\n";
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j <= sides; ++j) {
            float u = 2 * 3.14159265f * float(i) / rings, v = 2 * 3.14159265f * float(j) / sides;
            float x = (10 + 4 * std::cos(v)) * std::cos(u), z = (10 + 4 * std::cos(v)) * std::sin(u);
            obj += "v " + std::to_string(x) + " " + std::to_string(4 * std::sin(v)) + " " + std::to_string(z) + "\n";
            obj += "vt " + std::to_string(float(i) / rings * 4) + " " + std::to_string(float(j) / sides) + "\n";
        }
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < sides; ++j) {
            int a = i * (sides + 1) + j + 1, b = a + sides + 1;
            obj += "f " + std::to_string(a) + "/" + std::to_string(a) + " " + std::to_string(a + 1) + "/" +
                   std::to_string(a + 1) + " " + std::to_string(b + 1) + "/" + std::to_string(b + 1) + " " +
                   std::to_string(b) + "/" + std::to_string(b) + "\n";
        }
    writeFile((dir / "torus.obj").string(), obj);
    writeFile((dir / "torus.mtl").string(),
              "newmtl stripes\nKa 0.2 0.2 0.2\nKd 1 0.9 0.8\nKs 0.8 0.8 0.8\nNs 20\nmap_Kd stripes.png\n");
    Image stripes(64, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 64; ++x) {
            std::uint8_t* p = stripes.at(x, y);
            bool band = (x / 8) % 2 == 0;
            p[0] = band ? 230 : 40, p[1] = band ? 120 : 160, p[2] = std::uint8_t(y * 16), p[3] = 255;
        }
    writePng(stripes, (dir / "stripes.png").string());
    return (dir / "torus.obj").string();
}

TEST(BackendsAgree, GeneratedObjWithItsOwnTexture) {
    auto dir = freshTempDir("backends-torus");
    std::string path = writeTorusObj(dir);
    expectBackendsAgree({"torus-obj", fileScene(path, 4.0f / 3.0f), sized(200, 150)});
    expectBackendsAgree({"torus-obj-vertex", fileScene(path, 4.0f / 3.0f), sized(200, 150, Shading::Vertex)});
}

// Every scene of `phong bench --suite` (1- and 20-pixel triangles, whose tiles build their
// interpolants ahead; the million-triangle sphere; 8 lights; the maps; deep overdraw — whose
// layers project the map alike, so which layer wins is for the rasterizer's tests to check),
// at a size that is not a tile multiple.
class SuiteSceneAgrees : public ::testing::TestWithParam<std::string> {};

TEST_P(SuiteSceneAgrees, SoftAndGl) {
    cli::SuiteScene s = cli::makeSuiteScene(GetParam(), 250, 141);
    expectBackendsAgree({"suite-" + GetParam(), s.scene, s.options});
}

INSTANTIATE_TEST_SUITE_P(Suite, SuiteSceneAgrees, ::testing::ValuesIn(cli::suiteSceneNames()),
                         [](const auto& param) {
                             std::string name = param.param;
                             std::erase(name, '-');
                             return name;
                         });

} // namespace
} // namespace phong::testing
