// Rasterizer for 4× multisampling: the single-sample rasterizer run at each sample position.
#include "soft/rasterizer_msaa.hpp"

#include <algorithm>
#include <cstdlib>
#include <iterator>

namespace phong::soft {

namespace {

// Sample s's offset of edge e's constant (dcdx, dcdy are scaled by 256; the offsets are in 1/256 px).
std::int64_t edgeOffset(const EdgeFunction& e, int s) {
    const SampleOffset o = kSampleOffsets[s];
    return -std::int64_t(e.dcdx >> kFixedOrder) * o.x + std::int64_t(e.dcdy >> kFixedOrder) * o.y;
}

float sampleA0(const Plane& z, int s) {
    const SampleOffset o = kSampleOffsets[s];
    return z.a0 + (z.dadx * (float(o.x) / float(kFixedOne)) + z.dady * (float(o.y) / float(kFixedOne)));
}

} // namespace

SetupTriangle atSample(const SetupTriangle& t, int s) {
    SetupTriangle at = t;
    for (int i = 0; i < 3; ++i) at.edge[i].c += edgeOffset(t.edge[i], s);
    at.z.a0 = sampleA0(t.z, s);
    return at;
}

bool onePassFits(const SetupTriangle& t) {
    constexpr std::int64_t kLimit = std::int64_t(31) * kFixedOne * kFixedOne; // dcdx, dcdy are scaled by 256
    for (const EdgeFunction& e : t.edge)
        if (std::abs(std::int64_t(e.dcdx)) >= kLimit || std::abs(std::int64_t(e.dcdy)) >= kLimit) return false;
    return true;
}

// atSample's values without a copy of the triangle per sample (integer sums: the same in any order).
SampleEdges sampleEdges(const SetupTriangle& t, int x0, int y0) {
    SampleEdges out;
    for (int s = 0; s < kMsaaSamples; ++s) out.a0[s] = sampleA0(t.z, s);
    for (int i = 0; i < 3; ++i) {
        const EdgeFunction& f = t.edge[i];
        const std::int64_t atPixel = f.c - std::int64_t(f.dcdx) * x0 + std::int64_t(f.dcdy) * y0;
        out.base[i] = reducedEdge(atPixel + edgeOffset(f, 0));
        for (int s = 0; s < kMsaaSamples; ++s) // wraps as the steps do
            out.delta[i][s] =
                std::int32_t(std::uint32_t(reducedEdge(atPixel + edgeOffset(f, s))) - std::uint32_t(out.base[i]));
        out.maxDelta[i] = *std::max_element(std::begin(out.delta[i]), std::end(out.delta[i]));
    }
    return out;
}

void rasterizeTriangleMsaa(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY, MsaaTileBuffers& b,
                           bool avx2, bool avx512) {
    if (avx2 && onePassFits(t))
        return avx512 ? rasterizeSmallTriangleMsaaAvx512(t, id, tileX, tileY, b)
                      : rasterizeSmallTriangleMsaaAvx2(t, id, tileX, tileY, b);
    for (int s = 0; s < kMsaaSamples; ++s)
        rasterizeTriangle(atSample(t, s), id, tileX, tileY, b.sample[s], avx2, avx512);
}

} // namespace phong::soft
