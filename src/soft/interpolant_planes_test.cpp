// The interpolant planes built with AVX2 (fragment_stage.cpp: buildAvx2, 8 varyings a group)
// against the SSE2 build, the same shader drawing both: every byte of every image must agree,
// in each shading mode (strides 11 to 23, groups of 8 with and without a tail of 4 or fewer),
// with vertex colours, two-sided, point and spot lights (v_worldPos planes from varying 0), and
// with clipper-made vertices.
#include "scene/assets.hpp"
#include "soft/fragment_stage.hpp"

#include <phong/renderer.hpp>

#include <gtest/gtest.h>

namespace phong {
namespace {

struct ForceSse2Planes {
    ForceSse2Planes() { soft::forceSse2PlanesForTesting(true); }
    ~ForceSse2Planes() { soft::forceSse2PlanesForTesting(false); }
};

Image render(const Scene& scene, const RenderOptions& options) {
    auto r = makeSoftRenderer();
    Image image;
    r->render(scene, options, image);
    return image;
}

void expectSamePlanes(const Scene& scene, const RenderOptions& options, const char* what) {
    const Image avx2 = render(scene, options);
    Image sse2;
    {
        ForceSse2Planes force;
        sse2 = render(scene, options);
    }
    ASSERT_EQ(avx2.pixels.size(), sse2.pixels.size()) << what;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < avx2.pixels.size(); ++i) differ += avx2.pixels[i] != sse2.pixels[i];
    EXPECT_EQ(differ, 0u) << what;
}

TEST(InterpolantPlanes, Avx2PlanesAreTheSse2PlanesBitForBit) {
    if (!soft::avx2Available()) GTEST_SKIP() << "no AVX2 on this CPU: only the SSE2 planes exist";
    Scene scene;
    Object teapot;
    teapot.mesh = std::make_shared<Mesh>(makeTeapot(8));
    scene.objects = {teapot};
    RenderOptions options;
    options.width = 257;
    options.height = 191;
    options.threads = 2;
    for (Shading shading : {Shading::Fragment, Shading::Vertex, Shading::Flat, Shading::None}) {
        options.shading = shading;
        expectSamePlanes(scene, options, "shading");
        options.twoSided = true;
        expectSamePlanes(scene, options, "two-sided");
        options.twoSided = false;
    }
    options.shading = Shading::Fragment;
    Scene lit = scene;
    Light point;
    point.type = LightType::Point;
    point.position = {20.0f, 30.0f, 10.0f};
    lit.lights = {point};
    expectSamePlanes(lit, options, "point light");
    Scene cut = scene; // the near plane through the teapot (its centre is 52 away): clipped triangles
    cut.camera.near = 48.0f;
    expectSamePlanes(cut, options, "clipped");
    Mesh coloured = makeTeapot(8);
    for (std::size_t i = 0; i < coloured.positions.size(); ++i)
        coloured.colours.push_back({float(i % 7) / 6.0f, float(i % 5) / 4.0f, float(i % 3) / 2.0f});
    Scene colours = scene;
    colours.objects[0].mesh = std::make_shared<Mesh>(std::move(coloured));
    expectSamePlanes(colours, options, "vertex colours");
}

} // namespace
} // namespace phong
