// Rasterizer, AVX-512 part: the depth test of a block that a triangle covers whole (most of a
// large triangle's pixels), one 16-pixel row per vector instead of four 4×4 SSE2 steps; and
// small triangles one row of their bounds per vector.
// Compiled alone with the AVX-512 flags and no FMA contraction; rasterizer.cpp calls it only
// where avx512Available().
//
// Consumes: a SetupTriangle and a 16×16 block of the tile it covers (columns x0..x1, rows
//           y0..y1 of it, clipped to the triangle's bounds).
// Produces: the same depth, ids and covered row pairs as rasterizer.cpp's depthTest4x4, bit
//           for bit: z = (a0 + dadx·x) + dady·y in that order, clamped, × (2^24 − 1), rounded
//           to nearest even, compared LESS.
#include "soft/rasterizer.hpp"

#if !defined(__AVX512F__)
#error "rasterizer_avx512.cpp must be compiled with -mavx512f"
#endif

#include <algorithm>
#include <immintrin.h>

namespace phong::soft {

namespace {

// 0, 1, … 15 (a function, not a global: a static initializer would run AVX-512 code on any CPU).
__m512i lanes16() { return _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15); }

// a0 + dadx·x of z at the 16 columns from x.
__m512 zAlongRow(const SetupTriangle& t, int x) {
    const __m512 xs = _mm512_add_ps(_mm512_set1_ps(float(x)), _mm512_cvtepi32_ps(lanes16()));
    return _mm512_add_ps(_mm512_set1_ps(t.z.a0), _mm512_mul_ps(_mm512_set1_ps(t.z.dadx), xs));
}

// GL_LESS on 24-bit unorm depth for the `lanes` of the 16 pixels from `at` (row y): z =
// zx + dady·y, clamped, × (2^24 − 1), rounded to nearest even; the id stored where it wins.
// Masked loads and stores: nothing outside `lanes` is read or written.
// Returns the lanes' depths after the test (zero outside `lanes`).
__m512i depthTest16(TileBuffers& b, std::size_t at, __m512 zx, float dady, int y, __mmask16 lanes, __m512i id) {
    __m512 z = _mm512_add_ps(zx, _mm512_mul_ps(_mm512_set1_ps(dady), _mm512_set1_ps(float(y))));
    z = _mm512_min_ps(_mm512_max_ps(z, _mm512_setzero_ps()), _mm512_set1_ps(1.0f));
    const __m512i zq = _mm512_cvtps_epi32(_mm512_mul_ps(z, _mm512_set1_ps(16777215.0f)));
    const __m512i d = _mm512_maskz_loadu_epi32(lanes, &b.depth[at]);
    const __mmask16 pass = _mm512_mask_cmplt_epi32_mask(lanes, zq, d);
    _mm512_mask_storeu_epi32(&b.depth[at], pass, zq);
    _mm512_mask_storeu_epi32(&b.id[at], pass, id);
    return _mm512_mask_blend_epi32(pass, d, zq);
}

} // namespace

void writeCoveringTriangleAvx512(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY, TileBuffers& b) {
    // Against the clear depth 2^24 − 1 a pixel passes where its depth is below it: depthTest16's
    // result on a cleared row, without the load. Every row covered, every block's bound exact.
    const __m512i clear = _mm512_set1_epi32((1 << 24) - 1), idv = _mm512_set1_epi32(std::int32_t(id));
    __m512 zx[TileBuffers::kBlocksPerRow];
    for (int k = 0; k < TileBuffers::kBlocksPerRow; ++k) zx[k] = zAlongRow(t, tileX + 16 * k);
    for (int by = 0; by < TileBuffers::kBlocksPerRow; ++by) {
        __m512i most[TileBuffers::kBlocksPerRow];
        for (__m512i& m : most) m = _mm512_setzero_si512();
        for (int ly = 16 * by; ly < 16 * by + 16; ++ly) {
            const __m512 dy = _mm512_mul_ps(_mm512_set1_ps(t.z.dady), _mm512_set1_ps(float(tileY + ly)));
            for (int k = 0; k < TileBuffers::kBlocksPerRow; ++k) {
                __m512 z = _mm512_add_ps(zx[k], dy);
                z = _mm512_min_ps(_mm512_max_ps(z, _mm512_setzero_ps()), _mm512_set1_ps(1.0f));
                const __m512i zq = _mm512_cvtps_epi32(_mm512_mul_ps(z, _mm512_set1_ps(16777215.0f)));
                const __mmask16 pass = _mm512_cmplt_epi32_mask(zq, clear);
                const __m512i depth = _mm512_mask_blend_epi32(pass, clear, zq);
                const std::size_t at = std::size_t(ly * kTileSize + 16 * k);
                _mm512_store_si512(&b.depth[at], depth);
                _mm512_store_si512(&b.id[at], _mm512_maskz_mov_epi32(pass, idv));
                most[k] = _mm512_max_epu32(most[k], depth);
            }
        }
        for (int k = 0; k < TileBuffers::kBlocksPerRow; ++k)
            b.blockMax[by * TileBuffers::kBlocksPerRow + k] = std::uint32_t(_mm512_reduce_max_epu32(most[k]));
    }
    std::fill(std::begin(b.rowCovered), std::end(b.rowCovered), std::uint8_t(1));
}

std::uint32_t depthTestCoveredBlockAvx512(const SetupTriangle& t, std::uint32_t id, int x, int x0, int x1, int y0,
                                          int y1, int tileX, int tileY, TileBuffers& b) {
    const __m512 zx = zAlongRow(t, x);
    const __mmask16 columns = __mmask16(((1u << (x1 - x0 + 1)) - 1) << (x0 - x));
    const __m512i idv = _mm512_set1_epi32(std::int32_t(id));
    __m512i most = _mm512_setzero_si512();
    for (int y = y0; y <= y1; ++y) {
        const int ly = y - tileY;
        b.rowCovered[ly >> 1] = 1;
        most = _mm512_max_epu32(
            most, depthTest16(b, std::size_t(ly * kTileSize + (x - tileX)), zx, t.z.dady, y, columns, idv));
    }
    return std::uint32_t(_mm512_reduce_max_epu32(most));
}

// A 16×16 block that edges cross (`partial`: a bit per edge), one row of 16 per vector: the
// crossing edges' reduced values from the block's first pixel, where the SSE2 path classifies
// and evaluates each 4×4 block. Exact in 32 bits: an edge that crosses the block is within
// 2 × 15 steps of 0 on it. The edges that accept the whole block are not evaluated, as there.
void rasterizePartialBlockAvx512(const SetupTriangle& t, std::uint32_t id, int x, int y, const std::int64_t e0[3],
                                 unsigned partial, int tileX, int tileY, TileBuffers& b) {
    const int x0 = std::max(x, int(t.minX)), x1 = std::min(x + 15, int(t.maxX));
    const int y0 = std::max(y, int(t.minY)), y1 = std::min(y + 15, int(t.maxY));
    const __mmask16 columns = __mmask16(((1u << (x1 - x0 + 1)) - 1) << (x0 - x));
    __m512i edge[3], stepRow[3];
    int n = 0;
    for (int i = 0; i < 3; ++i) {
        if (!(partial & (1u << i))) continue;
        const std::int32_t sx = -(t.edge[i].dcdx >> kFixedOrder), sy = t.edge[i].dcdy >> kFixedOrder;
        edge[n] = _mm512_add_epi32(_mm512_set1_epi32(reducedEdge(e0[i]) + sy * (y0 - y)),
                                   _mm512_mullo_epi32(lanes16(), _mm512_set1_epi32(sx)));
        stepRow[n++] = _mm512_set1_epi32(sy);
    }
    const __m512 zx = zAlongRow(t, x);
    const __m512i idv = _mm512_set1_epi32(std::int32_t(id));
    for (int yy = y0; yy <= y1; ++yy) {
        const int ly = yy - tileY;
        __m512i any = edge[0];
        for (int i = 1; i < n; ++i) any = _mm512_or_si512(any, edge[i]);
        const __mmask16 inside = _mm512_mask_cmpge_epi32_mask(columns, any, _mm512_setzero_si512());
        b.rowCovered[ly >> 1] |= std::uint8_t(inside != 0);
        depthTest16(b, std::size_t(ly * kTileSize + (x - tileX)), zx, t.z.dady, yy, inside, idv);
        for (int i = 0; i < n; ++i) edge[i] = _mm512_add_epi32(edge[i], stepRow[i]);
    }
}

// A small triangle (bounds within 16×16 pixels) one row per vector: the 16 columns from its
// first, so that every row is one step, where the AVX2 rows of 8 aligned pixels take 2 or 3 for
// most triangles wider than a few pixels. The same reduced edge integers (stepped from another
// origin: the steps are exact), z as (a0 + dadx·x) + dady·y, and no pixel outside the bounds
// (none of them can be inside the triangle, so the AVX2 path leaves them as they are too).
void rasterizeSmallTriangleAvx512(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY, TileBuffers& b) {
    const int x0 = std::max(tileX, int(t.minX)), x1 = std::min(tileX + kTileSize - 1, int(t.maxX));
    const int y0 = std::max(tileY, int(t.minY)), y1 = std::min(tileY + kTileSize - 1, int(t.maxY));
    const __mmask16 columns = __mmask16((1u << (x1 - x0 + 1)) - 1u); // x1 − x0 ≤ 15: small bounds
    __m512i edge[3], stepRow[3];
    for (int i = 0; i < 3; ++i) {
        const std::int64_t e = t.edge[i].c - std::int64_t(t.edge[i].dcdx) * x0 + std::int64_t(t.edge[i].dcdy) * y0;
        const std::int32_t sx = -(t.edge[i].dcdx >> kFixedOrder), sy = t.edge[i].dcdy >> kFixedOrder;
        edge[i] =
            _mm512_add_epi32(_mm512_set1_epi32(reducedEdge(e)), _mm512_mullo_epi32(lanes16(), _mm512_set1_epi32(sx)));
        stepRow[i] = _mm512_set1_epi32(sy);
    }
    const __m512 zx = zAlongRow(t, x0);
    const __m512i idv = _mm512_set1_epi32(std::int32_t(id));
    for (int y = y0; y <= y1; ++y) {
        const int ly = y - tileY;
        // Inside where no edge value is negative (the sign of their OR), within the bounds.
        const __m512i any = _mm512_or_si512(_mm512_or_si512(edge[0], edge[1]), edge[2]);
        const __mmask16 inside = _mm512_mask_cmpge_epi32_mask(columns, any, _mm512_setzero_si512());
        b.rowCovered[ly >> 1] |= std::uint8_t(inside != 0);
        depthTest16(b, std::size_t(ly * kTileSize + (x0 - tileX)), zx, t.z.dady, y, inside, idv);
        for (int i = 0; i < 3; ++i) edge[i] = _mm512_add_epi32(edge[i], stepRow[i]);
    }
}

} // namespace phong::soft
