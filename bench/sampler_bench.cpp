// Micro-benchmark of the soft sampler: quads per second for trilinear and bilinear lookups,
// SSE2 and AVX2 paths against the portable scalar path. Consumes nothing; prints Google Benchmark rows.
#include "scene/assets.hpp"
#include "soft/fragment_stage.hpp" // avx2Available
#include "soft/sampler.hpp"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

using namespace phong;
using namespace phong::soft;

Texture randomChain(int size, Filter filter) {
    std::mt19937 rng(1);
    Texture tex;
    tex.filter = filter;
    for (int s = size; s >= 1; s /= 2) {
        Image img(s, s);
        for (auto& b : img.pixels) b = std::uint8_t(rng());
        tex.levels.push_back(img);
    }
    return tex;
}

// Quads like a textured teapot's: coordinates anywhere in [0, 2), 0.1 to 4 texels per pixel.
std::vector<QuadCoords> randomQuads(int count, int size) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> pos(0.0f, 2.0f), step(0.1f / float(size), 4.0f / float(size));
    std::vector<QuadCoords> quads(static_cast<std::size_t>(count));
    for (QuadCoords& q : quads) {
        const float s = pos(rng), t = pos(rng), dx = step(rng), dy = step(rng);
        q = {{s, s + dx, s, s + dx}, {t, t, t + dy, t + dy}};
    }
    return quads;
}

template <QuadColours (*Sample)(const Texture&, const QuadCoords&)> void run(benchmark::State& state, Filter filter) {
    const Texture tex = randomChain(512, filter);
    const std::vector<QuadCoords> quads = randomQuads(4096, 512);
    float sink = 0.0f;
    for (auto _ : state) {
        for (const QuadCoords& q : quads) sink += Sample(tex, q).r[3];
        benchmark::DoNotOptimize(sink);
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(quads.size()));
}

void BM_SampleQuadTrilinear(benchmark::State& state) { run<sampleQuad>(state, Filter::Trilinear); }
void BM_SampleQuadBilinear(benchmark::State& state) { run<sampleQuad>(state, Filter::Bilinear); }
void BM_SampleQuadScalarTrilinear(benchmark::State& state) { run<detail::sampleQuadScalar>(state, Filter::Trilinear); }
// The AVX2 fragment shader's sampler (both mip levels in one pass, gathers).
void BM_SampleQuadAvx2Trilinear(benchmark::State& state) {
    if (!avx2Available()) return state.SkipWithError("this CPU has no AVX2");
    run<detail::sampleQuadAvx2>(state, Filter::Trilinear);
}
BENCHMARK(BM_SampleQuadTrilinear);
BENCHMARK(BM_SampleQuadBilinear);
BENCHMARK(BM_SampleQuadScalarTrilinear);
BENCHMARK(BM_SampleQuadAvx2Trilinear);

} // namespace

// The span sampler (sampleSpansRgba8Avx512) over a 1920×1080 plane's 8×2 spans, 4 at a time,
// (s, t) linear across the frame as fullFramePlane makes them: `texelsPerPixel` on the 512²
// brick map, repeated, trilinear. Items: pixels.
void spans(benchmark::State& state, float texelsPerPixel) {
    if (!avx512Available()) return state.SkipWithError("this CPU has no AVX-512");
    const std::shared_ptr<const Texture> map = brickTexture();
    const float step = texelsPerPixel / 512.0f;
    alignas(64) float s[64], t[64], dx[64], dy[64];
    for (int k = 0; k < 64; ++k) {
        const int q = k >> 2, i = k & 3; // span q / 4, its quad q & 3, pixel i
        dx[k] = float(8 * (q >> 2) + 2 * (q & 3) + (i & 1)) + 0.5f, dy[k] = float(i >> 1) + 0.5f;
    }
    alignas(64) std::uint32_t out[64];
    std::uint32_t sink = 0;
    for (auto _ : state) {
        for (int y = 0; y < 1080; y += 2)
            for (int x = 0; x < 1920; x += 32) {
                for (int k = 0; k < 64; ++k) s[k] = (float(x) + dx[k]) * step, t[k] = (float(y) + dy[k]) * step;
                detail::sampleSpansRgba8Avx512(*map, s, t, 4, out);
                sink += out[5];
            }
        benchmark::DoNotOptimize(sink);
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * 1920 * 1080);
}
void BM_SampleSpansMinified(benchmark::State& state) { spans(state, 6.4f); }
void BM_SampleSpansNearOne(benchmark::State& state) { spans(state, 1.07f); }
BENCHMARK(BM_SampleSpansMinified)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SampleSpansNearOne)->Unit(benchmark::kMillisecond);
