// Rasterizer for 4× multisampling, AVX2 part (issue 17): a triangle's 4 samples in one
// pass over its rows, 8 pixels per vector, instead of rasterizer_avx2.cpp run once per sample.
// Compiled alone with -mavx2 (no FMA, so every float rounds as the SSE2 code's);
// rasterizer_msaa.cpp calls it only where avx2Available().
//
// Consumes: a SetupTriangle under 31 px (onePassFits; set up by setupTriangleMsaa), its tile.
// Produces: per sample the depth, ids and covered row pairs that rasterizeSmallTriangleAvx2
//           gives for atSample(t, s), bit for bit. A sample's reduced edge value differs from
//           sample 0's by a constant: E_s − E_0 at any pixel is the sample's offset term, and
//           the pixel steps (multiples of 256) leave the low 8 bits that the reduction drops
//           untouched, so (E_s − 1) >> 8 − (E_0 − 1) >> 8 is the same at every pixel. z is
//           (a0_s + dadx·x) + dady·y in that order, with a0_s from atSample.
//
// A group of 8 pixels whose samples all lie outside costs one test: an edge that rejects the
// sample where it is largest rejects all four.
#include "soft/depth_test_avx2.hpp"
#include "soft/rasterizer_msaa.hpp"

#if !defined(__AVX2__)
#error "rasterizer_msaa_avx2.cpp must be compiled with -mavx2"
#endif

#include <algorithm>
#include <immintrin.h>

namespace phong::soft {

void rasterizeSmallTriangleMsaaAvx2(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY,
                                    MsaaTileBuffers& b) {
    // Groups of 8 pixels aligned to 8 within the tile, as rasterizeSmallTriangleAvx2's.
    const int x0 = std::max(tileX, int(t.minX)) & ~7, x1 = std::min(tileX + kTileSize - 1, int(t.maxX));
    const int y0 = std::max(tileY, int(t.minY)), y1 = std::min(tileY + kTileSize - 1, int(t.maxY));
    const int groups = (x1 - x0) / 8 + 1; // 1 to kMaxGroups (onePassFits)
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);

    const SampleEdges se = sampleEdges(t, x0, y0);
    __m256i edge[3], stepGroup[3], stepRow[3], delta[3][kMsaaSamples], maxDelta[3];
    for (int i = 0; i < 3; ++i) {
        const std::int32_t sx = -(t.edge[i].dcdx >> kFixedOrder), sy = t.edge[i].dcdy >> kFixedOrder;
        edge[i] = _mm256_add_epi32(_mm256_set1_epi32(se.base[i]), _mm256_mullo_epi32(lane, _mm256_set1_epi32(sx)));
        stepGroup[i] = _mm256_set1_epi32(8 * sx);
        stepRow[i] = _mm256_set1_epi32(sy);
        for (int s = 0; s < kMsaaSamples; ++s) delta[i][s] = _mm256_set1_epi32(se.delta[i][s]);
        maxDelta[i] = _mm256_set1_epi32(se.maxDelta[i]);
    }

    // a0_s + dadx·x along each group's 8 columns, per sample (the first sum of z's order).
    __m256 zx[kMaxGroups][kMsaaSamples];
    const __m256 columns = _mm256_cvtepi32_ps(lane);
    for (int g = 0; g < groups; ++g) {
        const __m256 dzx =
            _mm256_mul_ps(_mm256_set1_ps(t.z.dadx), _mm256_add_ps(_mm256_set1_ps(float(x0 + 8 * g)), columns));
        for (int s = 0; s < kMsaaSamples; ++s) zx[g][s] = _mm256_add_ps(_mm256_set1_ps(se.a0[s]), dzx);
    }
    const __m256i idv = _mm256_set1_epi32(std::int32_t(id));

    for (int y = y0; y <= y1; ++y) {
        __m256i e0 = edge[0], e1 = edge[1], e2 = edge[2];
        const int ly = y - tileY;
        const __m256 zy = _mm256_mul_ps(_mm256_set1_ps(t.z.dady), _mm256_set1_ps(float(y)));
        for (int g = 0; g < groups; ++g) {
            const __m256i reach =
                _mm256_or_si256(_mm256_or_si256(_mm256_add_epi32(e0, maxDelta[0]), _mm256_add_epi32(e1, maxDelta[1])),
                                _mm256_add_epi32(e2, maxDelta[2]));
            // No branch per sample (its outcome is as good as random on small triangles): a
            // sample that covers nothing here changes nothing.
            if (_mm256_movemask_ps(_mm256_castsi256_ps(reach)) != 0xFF)
                for (int s = 0; s < kMsaaSamples; ++s) {
                    const __m256i outside =
                        _mm256_srai_epi32(_mm256_or_si256(_mm256_or_si256(_mm256_add_epi32(e0, delta[0][s]),
                                                                          _mm256_add_epi32(e1, delta[1][s])),
                                                          _mm256_add_epi32(e2, delta[2][s])),
                                          31);
                    TileBuffers& sb = b.sample[s];
                    sb.rowCovered[ly >> 1] |= std::uint8_t(_mm256_movemask_ps(_mm256_castsi256_ps(outside)) != 0xFF);
                    const __m256 z = _mm256_add_ps(zx[g][s], zy);
                    depthTest8(sb, std::size_t(ly * kTileSize + (x0 + 8 * g - tileX)), z, outside, idv);
                }
            e0 = _mm256_add_epi32(e0, stepGroup[0]);
            e1 = _mm256_add_epi32(e1, stepGroup[1]);
            e2 = _mm256_add_epi32(e2, stepGroup[2]);
        }
        for (int i = 0; i < 3; ++i) edge[i] = _mm256_add_epi32(edge[i], stepRow[i]);
    }
}

} // namespace phong::soft
