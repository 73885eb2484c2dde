// The soft back end's counters (RenderStats): fragments shaded equal the pixels triangles
// cover — counted independently from the image, where the background's alpha is 0 and a
// covered pixel's 255 — for any thread count, and the triangle counts of known meshes.
#include <phong/renderer.hpp>

#include <chrono>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace phong {
namespace {

std::uint64_t opaquePixels(const Image& image) {
    std::uint64_t n = 0;
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) n += image.pixels[i] == 255 ? 1 : 0;
    return n;
}

// The teapot over a transparent background, overlapping itself (spout, handle, lid).
Scene teapotScene() {
    Scene scene;
    Object teapot;
    teapot.mesh = std::make_shared<Mesh>(makeTeapot(6));
    scene.objects = {teapot};
    scene.background = {0.1f, 0.1f, 0.1f, 0.0f};
    return scene;
}

RenderOptions optionsOf(int w, int h, int threads) {
    RenderOptions options;
    options.width = w;
    options.height = h;
    options.threads = threads;
    return options;
}

TEST(RenderStats, FragmentsShadedEqualTheCoveredPixelsForAnyThreadCount) {
    Scene scene = teapotScene();
    auto renderer = makeSoftRenderer();
    EXPECT_EQ(renderer->lastStats().fragmentsShaded, 0u) << "before the first frame";
    for (int threads : {1, 3}) {
        Image image = renderer->render(scene, optionsOf(203, 157, threads));
        RenderStats stats = renderer->lastStats();
        EXPECT_GT(stats.fragmentsShaded, 1000u);
        EXPECT_EQ(stats.fragmentsShaded, opaquePixels(image)) << threads << " threads";
        EXPECT_EQ(stats.trianglesIn, scene.objects[0].mesh->triangleCount());
        // Inside the frustum, nothing culled: setup drops only the teapot's zero-area triangles
        // (its patches close at the lid and bottom) and those too small to hold a pixel centre.
        EXPECT_LE(stats.trianglesRasterized, stats.trianglesIn);
        EXPECT_GT(stats.trianglesRasterized, stats.trianglesIn / 2);
        EXPECT_GE(stats.tileTriangles, stats.trianglesRasterized);
    }
}

// Each pass's wall time is a measurement, not a count: only what holds on any machine is
// checked: every pass took some time, none more than the whole frame, and without a shadow
// the shadow pass is only the check that no light casts.
TEST(RenderStats, StageTimesAreEachPassOfTheFrame) {
    Scene scene = teapotScene();
    auto renderer = makeSoftRenderer();
    EXPECT_EQ(renderer->lastStats().stages.tileMs, 0.0) << "before the first frame";
    const auto start = std::chrono::steady_clock::now();
    renderer->render(scene, optionsOf(203, 157, 2));
    const double frameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const StageTimes s = renderer->lastStats().stages;
    for (double ms : {s.vertexMs, s.geometryMs, s.tileMs}) EXPECT_GT(ms, 0.0);
    EXPECT_GE(s.shadowMs, 0.0);
    EXPECT_LE(s.vertexMs + s.geometryMs + s.shadowMs + s.tileMs, frameMs);
}

TEST(RenderStats, AFullFramePlaneShadesEveryPixelOnceAndCullingCountsTrianglesOut) {
    Scene scene; // the plane y = 0 from straight above, larger than the view
    scene.camera.eye = {0.0f, 30.0f, 0.0f};
    scene.camera.up = {0.0f, 0.0f, -1.0f};
    Object plane;
    plane.mesh = std::make_shared<Mesh>(makePlane(100.0f));
    scene.objects = {plane, plane}; // twice: the second loses every depth test, shading nothing more
    auto renderer = makeSoftRenderer();
    RenderOptions options = optionsOf(130, 70, 2);
    renderer->render(scene, options);
    EXPECT_EQ(renderer->lastStats().fragmentsShaded, 130u * 70u);
    EXPECT_EQ(renderer->lastStats().trianglesIn, 4u);
    options.cull = Cull::Front; // the plane faces the eye: every triangle culled
    renderer->render(scene, options);
    EXPECT_EQ(renderer->lastStats().fragmentsShaded, 0u);
    EXPECT_EQ(renderer->lastStats().trianglesIn, 4u);
    EXPECT_EQ(renderer->lastStats().trianglesRasterized, 0u);
    EXPECT_EQ(renderer->lastStats().tileTriangles, 0u);
}

std::uint64_t pixelsTouched(const Image& image) { // alpha > 0: some sample covered
    std::uint64_t n = 0;
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) n += image.pixels[i] != 0 ? 1 : 0;
    return n;
}

// At --msaa 4 a pixel is shaded once per triangle its samples hold: for one triangle, exactly
// the pixels it touches (their alpha, resolved from 255 and the background's 0, is above 0);
// for the self-overlapping teapot, at least those, and fewer than twice as many.
TEST(RenderStats, FourSamplesShadeEachPixelOncePerTriangleItsSamplesHold) {
    Scene one;
    Object triangle;
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{-3.0f, -2.0f, 0.0f}, {4.0f, -1.0f, 0.0f}, {0.5f, 3.0f, 0.0f}};
    mesh->normals.assign(3, {0.0f, 0.0f, 1.0f});
    mesh->uvs = {{0.0f, 0.0f}, {1.0f, 0.0f}, {0.5f, 1.0f}};
    mesh->indices = {0, 1, 2};
    triangle.mesh = mesh;
    one.objects = {triangle};
    one.camera.eye = {0.0f, 0.0f, 10.0f};
    one.background = {0.1f, 0.1f, 0.1f, 0.0f};
    auto renderer = makeSoftRenderer();
    for (int threads : {1, 3}) {
        RenderOptions options = optionsOf(203, 157, threads);
        options.msaa = 4;
        Image image = renderer->render(one, options);
        EXPECT_GT(renderer->lastStats().fragmentsShaded, 2000u);
        EXPECT_EQ(renderer->lastStats().fragmentsShaded, pixelsTouched(image)) << threads << " threads";
        image = renderer->render(teapotScene(), options);
        EXPECT_GT(renderer->lastStats().fragmentsShaded, pixelsTouched(image));
        EXPECT_LT(renderer->lastStats().fragmentsShaded, 2 * pixelsTouched(image));
    }
}

} // namespace
} // namespace phong
