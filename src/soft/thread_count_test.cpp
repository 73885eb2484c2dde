// Byte identity across thread counts (the pool hands tiles and chunks to threads in an
// order that depends on timing): the same image and the same RenderStats counts with 1, 2, 3 and 7
// threads, on a scene with many tiles, three objects overlapping in depth, a mesh cut by the
// near plane (the clipper's vertices live in the chunks), and an odd-sized frame.
#include <phong/mesh.hpp>
#include <phong/renderer.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace phong {
namespace {

// The chapter's camera (eye 30, 30, 30) over a floor that runs under and behind the eye.
Scene crowdedScene() {
    Scene scene;
    Object floor;
    floor.mesh = std::make_shared<Mesh>(makePlane(80.0f));
    floor.world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -8.0f, 0.0f));
    floor.material.diffuse = {0.6f, 0.5f, 0.3f};
    Object teapot;
    teapot.mesh = std::make_shared<Mesh>(makeTeapot(8));
    Object sphere;
    sphere.mesh = std::make_shared<Mesh>(makeSphere(6.0f, 24, 48));
    sphere.world = glm::translate(glm::mat4(1.0f), glm::vec3(-4.0f, 2.0f, 12.0f));
    sphere.material.diffuse = {0.2f, 0.4f, 0.9f};
    scene.objects = {floor, teapot, sphere};
    return scene;
}

void expectSameStats(const RenderStats& a, const RenderStats& b, int threads) {
    EXPECT_EQ(a.trianglesIn, b.trianglesIn) << threads << " threads";
    EXPECT_EQ(a.trianglesRasterized, b.trianglesRasterized) << threads << " threads";
    EXPECT_EQ(a.tileTriangles, b.tileTriangles) << threads << " threads";
    EXPECT_EQ(a.fragmentsShaded, b.fragmentsShaded) << threads << " threads";
}

TEST(ThreadCount, ImagesAndStatsAreIdenticalWith1To7Threads) {
    const Scene scene = crowdedScene();
    for (Shading shading : {Shading::Fragment, Shading::None}) {
        RenderOptions options;
        options.width = 517, options.height = 389; // 9 × 7 tiles, the last row and column partial
        options.shading = shading;
        options.threads = 1;
        auto renderer = makeSoftRenderer();
        const Image one = renderer->render(scene, options);
        const RenderStats oneStats = renderer->lastStats();
        ASSERT_GT(oneStats.fragmentsShaded, 517u * 389u / 2) << "the scene covers most of the frame";
        for (int threads : {2, 3, 7}) {
            options.threads = threads;
            for (int frame = 0; frame < 3; ++frame) { // a renderer that kept its buffers, frame after frame
                EXPECT_EQ(renderer->render(scene, options).pixels, one.pixels)
                    << threads << " threads, frame " << frame;
                expectSameStats(renderer->lastStats(), oneStats, threads);
            }
        }
    }
}

} // namespace
} // namespace phong
