// Micro-benchmark of the soft sampler: quads per second for trilinear and bilinear lookups,
// SSE2 and AVX2 paths against the portable scalar path. Consumes nothing; prints Google Benchmark rows.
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
