// Issue 17, image quality beyond the chapter: 4× MSAA and shadow maps on both back ends. soft
// vs gl on scenes made for each feature (silhouettes, a thin-triangle fan, shared edges, a cube
// on a plane under a sun and a spot, the teapot's spout, a grazing sun), golden images, the
// one-sample path unchanged, thread-count determinism, and every new option's bad values.
// A failing comparison writes test-output/<name>.{actual,expected,diff}.png.
#include "support/image_expect.hpp"
#include "support/quality_scenes.hpp"
#include "support/run_phong.hpp"
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace phong::testing {
namespace {

void expectBackendsAgree(const std::string& name, const Scene& scene, const RenderOptions& options) {
    Image gl = glRenderer().render(scene, options);
    Image soft = softRenderer().render(scene, options);
    EXPECT_TRUE(imagesMatch(soft, gl, Tolerance{}, "quality-soft-vs-gl-" + name));
}

RenderOptions withShadows(int width, int height, int mapSize = 1024) {
    RenderOptions o = quality(width, height, 1, true);
    o.shadowSize = mapSize;
    return o;
}

TEST(Msaa, BackendsAgreeOnSilhouettesThinTrianglesAndSharedEdges) {
    expectBackendsAgree("teapot-msaa", chapterScene(), quality(256, 256, 4, false));
    expectBackendsAgree("fan-msaa", thinTriangleFan(), quality(200, 200, 4, false));
    expectBackendsAgree("grid-msaa", sharedEdgeGrid(), quality(200, 160, 4, false, Shading::None));
}

// Shading::None paints every triangle of the grid the same grey: a pixel away from the
// silhouette is exactly that grey on both back ends, whichever triangles its samples hit.
TEST(Msaa, SharedEdgesLeaveNoSeams) {
    const Scene scene = sharedEdgeGrid();
    const RenderOptions options = quality(200, 160, 4, false, Shading::None);
    for (Renderer* r : {&glRenderer(), &softRenderer()}) {
        Image img = r->render(scene, options);
        const std::uint8_t grey = 153, background = 26; // 0.6 · 255, 0.1 · 255 rounded
        int interior = 0, seams = 0;
        for (int y = 1; y + 1 < img.height; ++y)
            for (int x = 1; x + 1 < img.width; ++x) {
                bool nearEdge = false;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) nearEdge |= img.at(x + dx, y + dy)[0] != grey;
                if (img.at(x, y)[0] == background || nearEdge) continue;
                ++interior;
            }
        for (int y = 2; y + 2 < img.height; ++y)
            for (int x = 2; x + 2 < img.width; ++x) {
                bool inside = true; // a 5×5 neighbourhood without background: well inside the grid
                for (int dy = -2; dy <= 2; ++dy)
                    for (int dx = -2; dx <= 2; ++dx) inside &= img.at(x + dx, y + dy)[0] > background + 60;
                if (inside && img.at(x, y)[0] != grey) ++seams;
            }
        EXPECT_GT(interior, 10000) << r->description();
        EXPECT_EQ(seams, 0) << r->description();
    }
}

TEST(Msaa, EdgesGetIntermediateValuesThatOneSampleNeverHas) {
    const Scene scene = sharedEdgeGrid();
    Image one = softRenderer().render(scene, quality(200, 160, 1, false, Shading::None));
    Image four = softRenderer().render(scene, quality(200, 160, 4, false, Shading::None));
    auto between = [](const Image& img) {
        int n = 0;
        for (std::size_t i = 0; i < img.pixels.size(); i += 4) n += img.pixels[i] != 26 && img.pixels[i] != 153;
        return n;
    };
    EXPECT_EQ(between(one), 0);
    EXPECT_GT(between(four), 150); // the silhouette's partly covered pixels
}

TEST(Shadows, BackendsAgreeOnTheTestScenes) {
    expectBackendsAgree("cube-sun", cubeOnPlaneUnderSun(), withShadows(256, 256));
    expectBackendsAgree("cube-spot", cubeOnPlaneUnderSpot(), withShadows(256, 256));
    expectBackendsAgree("teapot-spout", teapotSpoutShadow(), withShadows(256, 256));
    RenderOptions both = withShadows(256, 256);
    both.msaa = 4;
    expectBackendsAgree("cube-sun-msaa", cubeOnPlaneUnderSun(), both);
}

TEST(Shadows, DefaultMapSizeAgreesToo) {
    expectBackendsAgree("cube-sun-2048", cubeOnPlaneUnderSun(), withShadows(200, 200, 2048));
}

// A surface lit at 5° above its horizon shadows nothing: with shadows on, the image is the
// one without, byte for byte (any acne would darken some of its pixels).
TEST(Shadows, GrazingLightLeavesNoAcne) {
    const Scene scene = planeUnderGrazingSun();
    for (Renderer* r : {&glRenderer(), &softRenderer()}) {
        Image off = r->render(scene, quality(256, 200, 1, false));
        Image on = r->render(scene, withShadows(256, 200));
        EXPECT_EQ(on.pixels, off.pixels) << r->description();
    }
}

TEST(Shadows, TheCubeDarkensThePlane) {
    Scene scene = cubeOnPlaneUnderSun();
    for (Renderer* r : {&glRenderer(), &softRenderer()}) {
        Image off = r->render(scene, quality(256, 256, 1, false));
        Image on = r->render(scene, withShadows(256, 256));
        int darker = 0, lighter = 0;
        for (std::size_t i = 0; i < on.pixels.size(); i += 4) {
            darker += on.pixels[i] + 8 < off.pixels[i];
            lighter += on.pixels[i] > off.pixels[i];
        }
        EXPECT_GT(darker, 400) << r->description(); // the cube's shadow on the plane
        EXPECT_EQ(lighter, 0) << r->description();  // a shadow never adds light
    }
}

// With no light that casts (a point light), --shadows draws the chapter's image.
TEST(Shadows, WithoutCastingLightsTheImageIsUnchanged) {
    Scene scene = cubeOnPlaneUnderSun();
    scene.lights[0].type = LightType::Point;
    scene.lights[0].position = glm::vec3(10, 30, 10);
    for (Renderer* r : {&glRenderer(), &softRenderer()})
        EXPECT_EQ(r->render(scene, withShadows(128, 128)).pixels, r->render(scene, quality(128, 128, 1, false)).pixels);
}

TEST(Quality, SoftIsByteIdenticalForAnyThreadCountWithMsaaAndShadows) {
    RenderOptions o = withShadows(200, 200);
    o.msaa = 4;
    const Scene scene = cubeOnPlaneUnderSpot();
    o.threads = 1;
    Image one = softRenderer().render(scene, o);
    for (int threads : {2, 3, 7}) {
        o.threads = threads;
        EXPECT_EQ(softRenderer().render(scene, o).pixels, one.pixels) << threads << " threads";
    }
}

bool updating() {
    const char* u = std::getenv("PHONG_UPDATE_GOLDEN");
    return u && std::string(u) == "1";
}

// Made by gl, the reference; soft is held to the same file (`make golden` regenerates).
void checkGolden(const std::string& name, const Scene& scene, const RenderOptions& options) {
    EXPECT_TRUE(matchesGolden(glRenderer().render(scene, options), name, Tolerance{}));
    if (updating()) return;
    EXPECT_TRUE(matchesGolden(softRenderer().render(scene, options), name, Tolerance{}));
}

TEST(Golden, ChaptersTeapotWithMsaa) { checkGolden("teapot-msaa", chapterScene(), quality(256, 256, 4, false)); }
TEST(Golden, CubeOnPlaneWithShadowsAndMsaa) {
    RenderOptions o = withShadows(256, 256);
    o.msaa = 4;
    checkGolden("cube-sun-shadows-msaa", cubeOnPlaneUnderSun(), o);
}

void expectExit(const std::string& args, int code, const std::string& needle) {
    RunResult r = runPhong(args);
    EXPECT_EQ(r.exitCode, code) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": one line\n" << r.err;
}

TEST(QualityCli, BadValuesOfEveryNewOptionAreOneLineUsageErrors) {
    const std::string out = (freshTempDir("quality-cli") / "x.png").string();
    for (const char* bad : {"2", "8", "0", "x", "4.5"})
        expectExit(std::string("render --msaa ") + bad + " -o " + out, 2, "--msaa: expected 1 or 4");
    for (const char* bad : {"8", "9000", "-1", "big"})
        expectExit(std::string("render --shadow-size ") + bad + " -o " + out, 2, "--shadow-size: expected 16 to 8192");
    expectExit("render --light point:pos=0,9,0:shadow=on -o " + out, 2, "shadow: not a key of a point light");
    expectExit("render --light directional:shadow=yes -o " + out, 2, "shadow: expected on or off");
    expectExit("compare --what shadow -o " + out, 2, "--what");
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(QualityCli, BadSceneFileKeysAreExitThree) {
    const std::filesystem::path dir = freshTempDir("quality-scene");
    const std::string objects = R"("objects": [{"mesh": "builtin:cube"}])";
    struct Bad {
        std::string json, needle;
    };
    for (const Bad& b :
         {Bad{R"({"msaa": 2, )" + objects + "}", "/msaa: expected 1 or 4"},
          Bad{R"({"shadowSize": 4, )" + objects + "}", "/shadowSize: expected an integer from 16 to 8192"},
          Bad{R"({"shadows": "yes", )" + objects + "}", "/shadows"},
          Bad{R"({"lights": [{"type": "point", "shadow": true}], )" + objects + "}", "/lights/0"},
          Bad{R"({"lights": [{"type": "spot", "shadow": 1}], )" + objects + "}", "/lights/0/shadow"}}) {
        const std::string path = (dir / "bad.json").string();
        writeFile(path, b.json);
        expectExit("render --scene " + path + " -o " + (dir / "x.png").string(), 3, b.needle);
    }
}

TEST(QualityCli, SceneFileKeysAndFlagsRenderAsTheLibraryDoes) {
    const std::filesystem::path dir = freshTempDir("quality-scene-ok");
    writeFile((dir / "s.json").string(), R"({"msaa": 4, "shadows": true, "shadowSize": 512, "size": "96x64",
        "lights": [{"type": "directional", "direction": [0.6, 1, 0.3], "shadow": true}],
        "objects": [{"mesh": "builtin:cube"}]})");
    RunResult r =
        runPhong("render --backend soft --scene " + (dir / "s.json").string() + " -o " + (dir / "a.png").string());
    EXPECT_EQ(r.exitCode, 0) << r.err;
    RunResult cmp =
        runPhong("compare --backend soft --size 96x64 --what shadows --light directional:dir=1,2,1:shadow=on -o " +
                 (dir / "c.png").string());
    EXPECT_EQ(cmp.exitCode, 0) << cmp.err;
    RunResult msaa = runPhong("compare --backend soft --size 96x64 --what msaa -o " + (dir / "m.png").string());
    EXPECT_EQ(msaa.exitCode, 0) << msaa.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "c.png") && std::filesystem::exists(dir / "m.png"));
}

} // namespace
} // namespace phong::testing
