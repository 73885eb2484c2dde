// Rasterizer for 4× multisampling, AVX-512 part (issue 17): rasterizer_msaa_avx2.cpp's one
// pass over a triangle's 4 samples with two rows per vector (8 pixels of row y in lanes
// 0..7, of row y + 1 in lanes 8..15), which halves the vectors a triangle of a few pixels
// takes. Compiled alone with the AVX-512 flags and no FMA contraction; rasterizer_msaa.cpp
// calls it only where avx512Available().
//
// Consumes: a SetupTriangle under 31 px (onePassFits; set up by setupTriangleMsaa), its tile.
// Produces: per sample the same depth, ids and covered row pairs as the AVX2 pass, bit for
//           bit: the same integer edge values, z = (a0_s + dadx·x) + dady·y in that order.
#include "soft/rasterizer_msaa.hpp"

#if !defined(__AVX512F__)
#error "rasterizer_msaa_avx512.cpp must be compiled with -mavx512f"
#endif

#include <algorithm>
#include <immintrin.h>

namespace phong::soft {

namespace {

// Rows y and y + 1 of a tile buffer's 8 columns from `at`, as one vector (row y + 1 only where
// `rows` has it: it may lie past the tile).
__m512i loadRows(const std::uint32_t* at, __mmask16 rows) {
    const __m256i lo = _mm256_load_si256(reinterpret_cast<const __m256i*>(at));
    const __m256i hi = _mm256_maskz_load_epi32(__mmask8(rows >> 8), at + kTileSize);
    return _mm512_inserti64x4(_mm512_castsi256_si512(lo), hi, 1);
}

void storeRows(std::uint32_t* at, __mmask16 lanes, __m512i v) {
    _mm256_mask_store_epi32(at, __mmask8(lanes), _mm512_castsi512_si256(v));
    _mm256_mask_store_epi32(at + kTileSize, __mmask8(lanes >> 8), _mm512_extracti64x4_epi64(v, 1));
}

} // namespace

void rasterizeSmallTriangleMsaaAvx512(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY,
                                      MsaaTileBuffers& b) {
    const int x0 = std::max(tileX, int(t.minX)) & ~7, x1 = std::min(tileX + kTileSize - 1, int(t.maxX));
    const int y0 = std::max(tileY, int(t.minY)), y1 = std::min(tileY + kTileSize - 1, int(t.maxY));
    const int groups = (x1 - x0) / 8 + 1; // 1 to kMaxGroups (onePassFits)
    const __m512i column = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2, 3, 4, 5, 6, 7);
    const __m512i row = _mm512_setr_epi32(0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1);

    const SampleEdges se = sampleEdges(t, x0, y0);
    __m512i edge[3], stepGroup[3], stepRows[3], delta[3][kMsaaSamples], maxDelta[3];
    for (int i = 0; i < 3; ++i) {
        const std::int32_t sx = -(t.edge[i].dcdx >> kFixedOrder), sy = t.edge[i].dcdy >> kFixedOrder;
        edge[i] = _mm512_add_epi32(_mm512_set1_epi32(se.base[i]),
                                   _mm512_add_epi32(_mm512_mullo_epi32(column, _mm512_set1_epi32(sx)),
                                                    _mm512_mullo_epi32(row, _mm512_set1_epi32(sy))));
        stepGroup[i] = _mm512_set1_epi32(8 * sx);
        stepRows[i] = _mm512_set1_epi32(2 * sy);
        for (int s = 0; s < kMsaaSamples; ++s) delta[i][s] = _mm512_set1_epi32(se.delta[i][s]);
        maxDelta[i] = _mm512_set1_epi32(se.maxDelta[i]);
    }

    // a0_s + dadx·x along each group's 8 columns, per sample (the first sum of z's order).
    __m512 zx[kMaxGroups][kMsaaSamples];
    const __m512 columns = _mm512_cvtepi32_ps(column);
    for (int g = 0; g < groups; ++g) {
        const __m512 dzx =
            _mm512_mul_ps(_mm512_set1_ps(t.z.dadx), _mm512_add_ps(_mm512_set1_ps(float(x0 + 8 * g)), columns));
        for (int s = 0; s < kMsaaSamples; ++s) zx[g][s] = _mm512_add_ps(_mm512_set1_ps(se.a0[s]), dzx);
    }
    const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f), unorm24 = _mm512_set1_ps(16777215.0f);
    const __m512i idv = _mm512_set1_epi32(std::int32_t(id)), none = _mm512_setzero_si512();

    for (int y = y0; y <= y1; y += 2) {
        __m512i e0 = edge[0], e1 = edge[1], e2 = edge[2];
        const int ly = y - tileY;
        const __mmask16 rows = y + 1 <= y1 ? __mmask16(0xFFFF) : __mmask16(0x00FF);
        // The row pairs of rows y and y + 1 (where `rows` lacks y + 1, which may lie past the
        // tile, the second is only OR-ed with 0).
        const int pair0 = ly >> 1, pair1 = std::min((ly + 1) >> 1, kTileSize / 2 - 1);
        const __m512 zy =
            _mm512_mul_ps(_mm512_set1_ps(t.z.dady), _mm512_cvtepi32_ps(_mm512_add_epi32(_mm512_set1_epi32(y), row)));
        // Each sample's coverage of the row pair, kept in registers and marked once after the
        // groups (a byte's read-modify-write per sample and group was a chain through memory).
        __mmask16 covered[kMsaaSamples] = {};
        for (int g = 0; g < groups; ++g) {
            const __m512i reach =
                _mm512_or_si512(_mm512_or_si512(_mm512_add_epi32(e0, maxDelta[0]), _mm512_add_epi32(e1, maxDelta[1])),
                                _mm512_add_epi32(e2, maxDelta[2]));
            // No branch per sample (its outcome is as good as random on small triangles): a
            // sample that covers nothing here stores nothing.
            if (_mm512_mask_cmpge_epi32_mask(rows, reach, none)) {
                const std::size_t at = std::size_t(ly * kTileSize + (x0 + 8 * g - tileX));
                for (int s = 0; s < kMsaaSamples; ++s) {
                    const __m512i all = _mm512_or_si512(
                        _mm512_or_si512(_mm512_add_epi32(e0, delta[0][s]), _mm512_add_epi32(e1, delta[1][s])),
                        _mm512_add_epi32(e2, delta[2][s]));
                    const __mmask16 inside = _mm512_mask_cmpge_epi32_mask(rows, all, none);
                    TileBuffers& sb = b.sample[s];
                    covered[s] = __mmask16(covered[s] | inside);
                    __m512 z = _mm512_add_ps(zx[g][s], zy);
                    z = _mm512_min_ps(_mm512_max_ps(z, zero), one);
                    const __m512i zq = _mm512_cvtps_epi32(_mm512_mul_ps(z, unorm24));
                    const __mmask16 pass =
                        _mm512_mask_cmplt_epi32_mask(inside, zq, loadRows(&sb.depth[at], rows)); // LESS
                    storeRows(&sb.depth[at], pass, zq);
                    storeRows(&sb.id[at], pass, idv);
                }
            }
            e0 = _mm512_add_epi32(e0, stepGroup[0]);
            e1 = _mm512_add_epi32(e1, stepGroup[1]);
            e2 = _mm512_add_epi32(e2, stepGroup[2]);
        }
        for (int s = 0; s < kMsaaSamples; ++s) {
            b.sample[s].rowCovered[pair0] |= std::uint8_t((covered[s] & 0x00FF) != 0);
            b.sample[s].rowCovered[pair1] |= std::uint8_t((covered[s] & 0xFF00) != 0);
        }
        for (int i = 0; i < 3; ++i) edge[i] = _mm512_add_epi32(edge[i], stepRows[i]);
    }
}

} // namespace phong::soft
