// The pixel probe (`phong probe`) against the soft back end: its quantized colour is the
// rendered pixel, for every shading mode, both specular models, back faces and point lights;
// its vectors are unit length and its barycentrics an affine combination; its terms sum to
// its colour; a background pixel says so.
#include "soft/probe.hpp"
#include "support/run_phong.hpp"
#include "support/scenes.hpp"

#include "scene/assets.hpp"

#include <gtest/gtest.h>

namespace phong::testing {
namespace {

constexpr int kWidth = 96, kHeight = 72;

Scene probeScene() {
    Scene scene;
    scene.objects = loadMesh("builtin:teapot:6"); // few triangles: each probe re-runs the geometry
    scene.camera.eye = {20.0f, 18.0f, 20.0f};
    return scene;
}

RenderOptions probeOptions(Shading shading, SpecularModel specular = SpecularModel::Phong) {
    RenderOptions o;
    o.width = kWidth, o.height = kHeight, o.shading = shading, o.specular = specular;
    return o;
}

void expectUnit(glm::vec3 v, const char* what, int x, int y) {
    EXPECT_NEAR(glm::length(v), 1.0f, 1e-5f) << what << " at " << x << "," << y;
}

// Probes every 4th pixel; returns how many were covered (so that callers can insist on some).
int expectProbeMatchesRender(const Scene& scene, const RenderOptions& options) {
    Image image = softRenderer().render(scene, options);
    int covered = 0;
    for (int y = 1; y < kHeight; y += 4)
        for (int x = 2; x < kWidth; x += 4) {
            soft::PixelProbe p = soft::probePixel(scene, options, x, y);
            const std::uint8_t* pixel = image.at(x, y);
            for (int c = 0; c < 4; ++c)
                if (p.rgba8[c] != pixel[c]) { // one report is enough: the rest would repeat it
                    ADD_FAILURE() << "channel " << c << " at " << x << "," << y << ": probe " << int(p.rgba8[c])
                                  << ", render " << int(pixel[c]);
                    return covered;
                }
            if (!p.covered) continue;
            ++covered;
            EXPECT_NEAR(p.barycentric.x + p.barycentric.y + p.barycentric.z, 1.0f, 1e-4f);
            // A covered centre may lie a hair outside the float triangle: setup snaps corners to 1/256 px.
            for (int i = 0; i < 3; ++i) EXPECT_GT(p.barycentric[i], -1e-2f) << x << "," << y;
            if (options.shading == Shading::Fragment || options.shading == Shading::Flat) {
                expectUnit(p.n, "n", x, y);
                expectUnit(p.v, "v", x, y);
                for (const soft::LightProbe& l : p.lights) {
                    expectUnit(l.l, "l", x, y);
                    expectUnit(l.r, "r", x, y);
                }
                glm::vec3 sum = p.terms.diffuse + p.terms.specular + p.terms.ambient + p.terms.emissive;
                EXPECT_EQ(sum, p.colour); // the four terms are the colour, exactly
            }
        }
    return covered;
}

TEST(Probe, ColourIsTheSoftPixelInEveryShadingMode) {
    Scene scene = probeScene();
    for (Shading s : {Shading::Fragment, Shading::Vertex, Shading::None, Shading::Flat}) {
        SCOPED_TRACE(int(s));
        EXPECT_GT(expectProbeMatchesRender(scene, probeOptions(s)), 50);
    }
}

TEST(Probe, ColourIsTheSoftPixelWithBlinnBackFacesAndAPointLight) {
    Scene scene = probeScene();
    scene.objects[0].material.shininess = 20.0f;
    Light lamp;
    lamp.type = LightType::Point;
    lamp.position = {5.0f, 25.0f, 10.0f};
    lamp.attenuation = {1.0f, 0.01f, 0.0f};
    scene.lights.push_back(lamp);
    RenderOptions options = probeOptions(Shading::Fragment, SpecularModel::Blinn);
    options.twoSided = true;
    EXPECT_GT(expectProbeMatchesRender(scene, options), 50);
    options.shading = Shading::Vertex;
    EXPECT_GT(expectProbeMatchesRender(scene, options), 50);
}

TEST(Probe, BackgroundPixelSaysSo) {
    soft::PixelProbe p = soft::probePixel(probeScene(), probeOptions(Shading::Fragment), 0, 0);
    EXPECT_FALSE(p.covered);
    EXPECT_EQ(int(p.rgba8[0]), 26); // 0.1 · 255, rounded
}

TEST(Probe, CommandPrintsTheChapterNamesAndJson) {
    RunResult text = runPhong("probe builtin:teapot:6 --size 96x72 --eye 20,18,20 --pixel 48,40");
    ASSERT_EQ(text.exitCode, 0) << text.err;
    for (const char* word : {"triangle", "barycentrics", "v_normal", "v_view", "n.l", "r.v", "diffuse", "specular",
                             "ambient", "emissive", "rgba8"})
        EXPECT_NE(text.out.find(word), std::string::npos) << word << " in:\n" << text.out;
    RunResult json = runPhong("probe builtin:teapot:6 --size 96x72 --eye 20,18,20 --pixel 48,40 --json");
    ASSERT_EQ(json.exitCode, 0) << json.err;
    EXPECT_NE(json.out.find("\"r_dot_v\""), std::string::npos);
    RunResult outside = runPhong("probe --size 96x72 --pixel 96,0");
    EXPECT_EQ(outside.exitCode, 2);
    EXPECT_NE(outside.err.find("--pixel"), std::string::npos);
}

} // namespace
} // namespace phong::testing
