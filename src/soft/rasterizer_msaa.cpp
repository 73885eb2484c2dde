// Rasterizer for 4× multisampling: the single-sample rasterizer run at each sample position.
#include "soft/rasterizer_msaa.hpp"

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

void rasterizeTriangleMsaa(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY, MsaaTileBuffers& b,
                           bool avx2, bool avx512) {
    if (t.small && avx2) return rasterizeSmallTriangleMsaaAvx2(t, id, tileX, tileY, b);
    for (int s = 0; s < kMsaaSamples; ++s)
        rasterizeTriangle(atSample(t, s), id, tileX, tileY, b.sample[s], avx2, avx512);
}

} // namespace phong::soft
