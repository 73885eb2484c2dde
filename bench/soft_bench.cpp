// Micro-benchmarks of the soft back end: whole frames at 1920×1080 with 2 threads (the
// numbers `phong bench` compares with llvmpipe), and its stages one at a time — setup,
// rasterization, fragment shading — so that later work can see where the time goes.
#include "scene/assets.hpp"
#include "soft/coverage_probe.hpp"
#include "soft/fragment_shader.hpp"
#include "soft/fragment_stage.hpp"
#include "soft/framebuffer.hpp"
#include "soft/rasterizer.hpp"
#include "soft/setup.hpp"

#include <phong/renderer.hpp>

#include <benchmark/benchmark.h>

#include <array>
#include <immintrin.h>
#include <memory>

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

// The dense sphere's triangles (about 3 pixels each) in window coordinates, both facings.
std::vector<std::array<glm::vec4, 3>> smallTriangles() {
    std::vector<std::array<glm::vec4, 3>> tris;
    for (int i = 0; i < 20000; ++i) {
        glm::vec4 p(float(i * 37 % 180) + 4.3f, float(i * 91 % 180) + 4.7f, float(i % 97) / 97.0f, 1.0f);
        glm::vec4 b = p + glm::vec4(3.1f, 0.4f, 0.01f, 0.0f), c = p + glm::vec4(0.8f, 2.9f, 0.02f, 0.0f);
        tris.push_back(i % 2 ? std::array{p, b, c} : std::array{p, c, b});
    }
    return tris;
}

// Setup alone: snap, area and facing, bounds, edge functions, the pixel-centre test, z plane.
void BM_SoftSetup(benchmark::State& state) {
    const auto tris = smallTriangles();
    phong::soft::SetupTriangle out;
    int order[3];
    std::int64_t kept = 0;
    for (auto _ : state) {
        for (const auto& t : tris) kept += phong::soft::setupTriangle(t.data(), phong::Cull::None, 192, 192, out, order);
        benchmark::DoNotOptimize(kept);
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(tris.size()));
}
BENCHMARK(BM_SoftSetup);

// Rasterization alone: the same triangles, set up once, depth-tested into their tiles.
void BM_SoftRasterize(benchmark::State& state) {
    std::vector<phong::soft::SetupTriangle> setUp;
    for (const auto& t : smallTriangles()) {
        phong::soft::SetupTriangle s;
        int order[3];
        if (phong::soft::setupTriangle(t.data(), phong::Cull::None, 192, 192, s, order)) setUp.push_back(s);
    }
    auto tile = std::make_unique<phong::soft::TileBuffers>();
    for (auto _ : state) {
        phong::soft::clearTile(*tile);
        std::uint32_t id = 0;
        for (const phong::soft::SetupTriangle& t : setUp)
            for (int ty = t.minY >> 6; ty <= t.maxY >> 6; ++ty)
                for (int tx = t.minX >> 6; tx <= t.maxX >> 6; ++tx)
                    phong::soft::rasterizeTriangle(t, ++id, tx * 64, ty * 64, *tile);
        benchmark::DoNotOptimize(tile->id[0]);
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(setUp.size()));
    state.SetLabel(phong::soft::avx2Available() ? "avx2" : "sse2");
}
BENCHMARK(BM_SoftRasterize);

// Fragment shading alone: the chapter's fragment shader on one quad of the teapot's material
// and the sun (SSE2 build, 4 pixels per call; the AVX2 build shades two quads per call).
void BM_SoftShadeQuad(benchmark::State& state) {
    phong::Scene scene;
    scene.objects = phong::loadMesh("builtin:teapot");
    std::vector<phong::soft::VertexBuffer> vertices(1);
    const phong::Mesh* mesh = scene.objects[0].mesh.get();
    const phong::soft::FrameShading frame =
        phong::soft::frameShading(scene, fullHd(1), vertices, std::span<const phong::Mesh* const>(&mesh, 1));
    phong::soft::FragmentStage::Interpolants in;
    in.oneOverW = {1.0f, 0.0f, 0.0f};
    const float planes[][3] = {{0, 0.1f, 0}, {0, 0, 0.1f}, {5, 0, 0}, {0.2f, 0.01f, 0}, {0.3f, 0, 0.01f}, {0.9f, 0, 0},
                               {0.1f, 0.01f, 0}, {0.2f, 0, 0.01f}, {1, 0, 0}, {0, 0.002f, 0}, {0, 0, 0.002f}};
    for (int k = 0; k < 11; ++k) in.attribute[k] = {planes[k][0], planes[k][1], planes[k][2]};
    float sink = 0.0f;
    int x = 0;
    for (auto _ : state) {
        sink += phong::soft::shadeQuad(frame, in, x, 64).r[0];
        x = (x + 2) & 255;
        benchmark::DoNotOptimize(sink);
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * 4);
}
BENCHMARK(BM_SoftShadeQuad);

// The span shader alone (AVX-512): a 1920×1080 plane facing the camera, the teapot's material,
// brick map and sun, range(1) / 100 texels of the 512² map per pixel; lit per fragment
// (range(0) = 0), texturing only (1) or lit without the map (2): shadeSpansAvx512 over every
// 32×2 pixels, in the renderer's floating-point mode. Items: pixels. The three modes side by
// side show what the lighting and the sampler each cost (their sum: they do not overlap).
void BM_SoftShadeSpans(benchmark::State& state) {
    if (!phong::soft::avx512Available()) return state.SkipWithError("this CPU has no AVX-512");
    phong::Scene scene;
    scene.objects = phong::loadMesh("builtin:teapot");
    if (state.range(0) == 2) scene.objects[0].material.diffuseMap = nullptr;
    std::vector<phong::soft::VertexBuffer> vertices(1);
    const phong::Mesh* mesh = scene.objects[0].mesh.get();
    const phong::RenderOptions options = fullHd(1, state.range(0) == 1 ? phong::Shading::None : phong::Shading::Fragment);
    const phong::soft::FrameShading frame =
        phong::soft::frameShading(scene, options, vertices, std::span<const phong::Mesh* const>(&mesh, 1));
    const float step = float(state.range(1)) / 100.0f / 512.0f;
    phong::soft::FragmentStage::Interpolants in;
    in.oneOverW = {0.01f, 0.0f, 0.0f}; // w = 100 everywhere
    auto plane = [&](int at, float a0, float dadx, float dady) {
        in.attribute[at] = {a0 * 0.01f, dadx * 0.01f, dady * 0.01f};
    };
    namespace varying = phong::soft::varying;
    plane(varying::normal, 0.0f, 0.0f, 0.0f), plane(varying::normal + 1, 0.0f, 0.0f, 0.0f),
        plane(varying::normal + 2, 1.0f, 0.0f, 0.0f);
    plane(varying::view, 0.5f, -0.0005f, 0.0f), plane(varying::view + 1, 0.3f, 0.0f, -0.0005f),
        plane(varying::view + 2, 1.0f, 0.0f, 0.0f);
    plane(varying::uv, 0.0f, step, 0.0f), plane(varying::uv + 1, 0.0f, 0.0f, step);
    phong::Image image(1920, 1080);
    const phong::soft::Framebuffer fb = phong::soft::makeFramebuffer(image, glm::vec4(0.0f));
    const unsigned mode = _mm_getcsr();
    _mm_setcsr(0x1F80u | 0x8040u); // the renderer's frame mode: denormals flushed (FrameFloatMode)
    for (auto _ : state) {
        for (int y = 0; y < 1080; y += 2)
            for (int x = 0; x < 1920; x += 32) phong::soft::shadeSpansAvx512(frame, in, x, y, 4, fb);
        benchmark::DoNotOptimize(image.pixels[4000]);
    }
    _mm_setcsr(mode);
    state.SetItemsProcessed(std::int64_t(state.iterations()) * 1920 * 1080);
}
BENCHMARK(BM_SoftShadeSpans)->ArgsProduct({{0, 1, 2}, {30, 107, 640}})->Unit(benchmark::kMillisecond);

} // namespace
