// Rasterizer, AVX2 part: small triangles (within 16×16 pixels, most of a dense mesh's) one
// row of their bounds at a time, 8 pixels per vector, instead of 4×4 blocks. Compiled alone
// with -mavx2 (no FMA, so every float rounds as the SSE2 code's); rasterizer.cpp calls it
// only where avx2Available().
//
// Consumes: a small SetupTriangle and its tile, like rasterizer.cpp's smallTriangle.
// Produces: the same depth, ids and covered row pairs, bit for bit: the edge values are the
//           same integers (reduced as rasterizer.cpp describes, stepped from any origin), and
//           z is (a0 + dadx·x) + dady·y in that order, as depthTest4x4 computes it.
//
// Rows outside the triangle's bounds are skipped, and a row stops costing anything past its
// last covered group: a triangle 3 pixels across takes about 3 row steps, not a 4×4 block's
// 4 rows × 3 edges plus a depth test per row.
#include "soft/depth_test_avx2.hpp"
#include "soft/rasterizer.hpp"

#if !defined(__AVX2__)
#error "rasterizer_avx2.cpp must be compiled with -mavx2"
#endif

#include <algorithm>
#include <immintrin.h>

namespace phong::soft {

void rasterizeSmallTriangleAvx2(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY, TileBuffers& b) {
    // Groups of 8 pixels aligned to 8 within the tile, so every group stays inside the tile.
    const int x0 = std::max(tileX, int(t.minX)) & ~7, x1 = std::min(tileX + kTileSize - 1, int(t.maxX));
    const int y0 = std::max(tileY, int(t.minY)), y1 = std::min(tileY + kTileSize - 1, int(t.maxY));
    const int groups = (x1 - x0) / 8 + 1; // 1 to 3: a small triangle's bounds span at most 16 pixels
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);

    // Reduced edge values at the first group of row y0 (E > 0 ⟺ value ≥ 0), their steps.
    __m256i edge[3], stepGroup[3], stepRow[3];
    for (int i = 0; i < 3; ++i) {
        const std::int64_t e = t.edge[i].c - std::int64_t(t.edge[i].dcdx) * x0 + std::int64_t(t.edge[i].dcdy) * y0;
        const std::int32_t sx = -(t.edge[i].dcdx >> kFixedOrder), sy = t.edge[i].dcdy >> kFixedOrder;
        edge[i] = _mm256_add_epi32(_mm256_set1_epi32(reducedEdge(e)), _mm256_mullo_epi32(lane, _mm256_set1_epi32(sx)));
        stepGroup[i] = _mm256_set1_epi32(8 * sx);
        stepRow[i] = _mm256_set1_epi32(sy);
    }

    // z along each group's 8 columns: a0 + dadx·x.
    __m256 zx[3];
    const __m256 columns = _mm256_cvtepi32_ps(lane);
    for (int g = 0; g < groups; ++g)
        zx[g] = _mm256_add_ps(
            _mm256_set1_ps(t.z.a0),
            _mm256_mul_ps(_mm256_set1_ps(t.z.dadx), _mm256_add_ps(_mm256_set1_ps(float(x0 + 8 * g)), columns)));
    const __m256i idv = _mm256_set1_epi32(std::int32_t(id));

    for (int y = y0; y <= y1; ++y) {
        __m256i e0 = edge[0], e1 = edge[1], e2 = edge[2];
        const int ly = y - tileY;
        const __m256 zy = _mm256_mul_ps(_mm256_set1_ps(t.z.dady), _mm256_set1_ps(float(y)));
        for (int g = 0; g < groups; ++g) {
            // Outside where any edge value is negative: the sign of their OR. No branch on it:
            // whether a row of a 1-pixel triangle covers anything is a coin toss, and a
            // depth test of 8 lanes all outside changes nothing.
            const __m256i outside = _mm256_srai_epi32(_mm256_or_si256(_mm256_or_si256(e0, e1), e2), 31);
            b.rowCovered[ly >> 1] |= std::uint8_t(_mm256_movemask_ps(_mm256_castsi256_ps(outside)) != 0xFF);
            depthTest8(b, std::size_t(ly * kTileSize + (x0 + 8 * g - tileX)), _mm256_add_ps(zx[g], zy), outside, idv);
            e0 = _mm256_add_epi32(e0, stepGroup[0]);
            e1 = _mm256_add_epi32(e1, stepGroup[1]);
            e2 = _mm256_add_epi32(e2, stepGroup[2]);
        }
        for (int i = 0; i < 3; ++i) edge[i] = _mm256_add_epi32(edge[i], stepRow[i]);
    }
}

} // namespace phong::soft
