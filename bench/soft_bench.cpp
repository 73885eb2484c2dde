// Micro-benchmarks of the soft back end: whole frames at 1920×1080 with 2 threads (the
// numbers `phong bench` compares with llvmpipe), and the stages that dominate them.
#include "soft/coverage_probe.hpp"
#include "scene/assets.hpp"

#include <phong/renderer.hpp>

#include <benchmark/benchmark.h>

namespace {

phong::RenderOptions fullHd(int threads, phong::Shading shading = phong::Shading::Fragment) {
    phong::RenderOptions o;
    o.width = 1920;
    o.height = 1080;
    o.threads = threads;
    o.shading = shading;
    return o;
}

void frames(benchmark::State& state, const phong::Scene& scene, const phong::RenderOptions& options) {
    auto renderer = phong::makeSoftRenderer();
    renderer->render(scene, options); // warm-up: thread pool, caches
    phong::Image image;
    for (auto _ : state) {
        renderer->render(scene, options, image);
        benchmark::DoNotOptimize(image.pixels.data());
    }
    state.SetLabel(renderer->description());
}

// The chapter's teapot with its brick texture and camera.
void BM_SoftTeapot1080p(benchmark::State& state) {
    phong::Scene scene;
    scene.objects = phong::loadMesh("builtin:teapot");
    frames(state, scene, fullHd(int(state.range(0)), phong::Shading(state.range(1))));
}
BENCHMARK(BM_SoftTeapot1080p)
    ->ArgsProduct({{1, 2}, {int(phong::Shading::Fragment), int(phong::Shading::Vertex)}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// A 1M-triangle sphere filling most of the frame: geometry-bound (triangles of ~2 pixels).
void BM_SoftSphere1M(benchmark::State& state) {
    phong::Scene scene;
    phong::Object sphere;
    sphere.mesh = std::make_shared<phong::Mesh>(phong::makeSphere(17.0f, 512, 1024));
    sphere.material.diffuseMap = phong::brickTexture();
    scene.objects = {sphere};
    frames(state, scene, fullHd(int(state.range(0))));
}
BENCHMARK(BM_SoftSphere1M)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Setup + rasterization alone: 20 000 small triangles through the coverage probe's path.
void BM_SoftSetupAndRaster(benchmark::State& state) {
    std::vector<glm::vec2> tris;
    for (int i = 0; i < 20000; ++i) {
        glm::vec2 p(float(i * 37 % 500) + 0.3f, float(i * 91 % 500) + 0.7f);
        tris.insert(tris.end(), {p, p + glm::vec2(3.1f, 0.4f), p + glm::vec2(0.8f, 2.9f)});
    }
    for (auto _ : state) benchmark::DoNotOptimize(phong::soft::coverageOfWindow(tris, 512, 512));
}
BENCHMARK(BM_SoftSetupAndRaster)->Unit(benchmark::kMillisecond);

} // namespace
