// Rasterizer for 4× multisampling: the single-sample rasterizer run at each sample position.
#include "soft/rasterizer_msaa.hpp"

#include <algorithm>
#include <cstdlib>
#include <iterator>

namespace phong::soft {

SetupTriangle atSample(const SetupTriangle& t, int s) {
    const SampleOffset o = kSampleOffsets[s];
    SetupTriangle at = t;
    for (int i = 0; i < 3; ++i) // dcdx, dcdy are scaled by 256; the offsets are in 1/256 px
        at.edge[i].c +=
            -std::int64_t(t.edge[i].dcdx >> kFixedOrder) * o.x + std::int64_t(t.edge[i].dcdy >> kFixedOrder) * o.y;
    at.z.a0 = t.z.a0 + (t.z.dadx * (float(o.x) / float(kFixedOne)) + t.z.dady * (float(o.y) / float(kFixedOne)));
    return at;
}

bool onePassFits(const SetupTriangle& t) {
    constexpr std::int64_t kLimit = std::int64_t(31) * kFixedOne * kFixedOne; // dcdx, dcdy are scaled by 256
    for (const EdgeFunction& e : t.edge)
        if (std::abs(std::int64_t(e.dcdx)) >= kLimit || std::abs(std::int64_t(e.dcdy)) >= kLimit) return false;
    return true;
}

SampleEdges sampleEdges(const SetupTriangle& t, int x0, int y0) {
    SampleEdges out;
    for (int s = 0; s < kMsaaSamples; ++s) {
        const SetupTriangle at = atSample(t, s);
        out.a0[s] = at.z.a0;
        for (int i = 0; i < 3; ++i) {
            const EdgeFunction& f = at.edge[i];
            const std::int32_t e = reducedEdge(f.c - std::int64_t(f.dcdx) * x0 + std::int64_t(f.dcdy) * y0);
            if (s == 0) out.base[i] = e;
            out.delta[i][s] = std::int32_t(std::uint32_t(e) - std::uint32_t(out.base[i])); // wraps as the steps do
        }
    }
    for (int i = 0; i < 3; ++i) out.maxDelta[i] = *std::max_element(std::begin(out.delta[i]), std::end(out.delta[i]));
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
