// Rasterizer: block descent with 64-bit trivial accept/reject per block and 32-bit SIMD edge
// evaluation inside partially covered 4×4 blocks; small triangles by rows of 8 pixels with
// AVX2 where the CPU has it (rasterizer_avx2.cpp), by 4×4 blocks with SSE2 elsewhere; fully
// covered and partly covered 16×16 blocks by rows of 16 with AVX-512 (rasterizer_avx512.cpp).
#include "soft/rasterizer.hpp"

#include "soft/fragment_stage.hpp" // avx2Available

#include <immintrin.h>

#include <algorithm>
#include <cmath>

namespace phong::soft {

namespace {

constexpr std::uint32_t kDepthClear = (1u << 24) - 1;

// An edge over one block: E at the block's first pixel and its extremes over the block.
struct EdgeAtBlock {
    std::int64_t e0, min, max;
};

EdgeAtBlock edgeAtBlock(const EdgeFunction& f, int x, int y, int size) {
    std::int64_t e0 = f.c - std::int64_t(f.dcdx) * x + std::int64_t(f.dcdy) * y;
    std::int64_t stepX = -std::int64_t(f.dcdx) * (size - 1), stepY = std::int64_t(f.dcdy) * (size - 1);
    return {e0, e0 + std::min<std::int64_t>(stepX, 0) + std::min<std::int64_t>(stepY, 0),
            e0 + std::max<std::int64_t>(stepX, 0) + std::max<std::int64_t>(stepY, 0)};
}

enum class Cover { None, Partial, Full };

// Classifies a size×size block; `partial` gets a bit per edge that crosses it.
Cover classify(const SetupTriangle& t, int x, int y, int size, EdgeAtBlock at[3], unsigned& partial) {
    partial = 0;
    for (int i = 0; i < 3; ++i) {
        at[i] = edgeAtBlock(t.edge[i], x, y, size);
        if (at[i].max <= 0) return Cover::None;
        if (at[i].min <= 0) partial |= 1u << i;
    }
    return partial ? Cover::Partial : Cover::Full;
}


// Clears in `inside` (4 rows) the pixels where the reduced edge value is negative.
void edgeMask4x4(std::int32_t base, std::int32_t sx, std::int32_t sy, __m128i inside[4]) {
    __m128i e = _mm_add_epi32(_mm_set1_epi32(base), _mm_setr_epi32(0, sx, 2 * sx, 3 * sx));
    for (int r = 0; r < 4; ++r) {
        inside[r] = _mm_andnot_si128(_mm_srai_epi32(e, 31), inside[r]);
        e = _mm_add_epi32(e, _mm_set1_epi32(sy));
    }
}

// 16-bit mask, bit 4·row + column.
unsigned packMask(const __m128i inside[4]) {
    __m128i packed = _mm_packs_epi16(_mm_packs_epi32(inside[0], inside[1]), _mm_packs_epi32(inside[2], inside[3]));
    return unsigned(_mm_movemask_epi8(packed));
}

// Coverage of a 4×4 block from the edges that cross it.
unsigned coverage4x4(const SetupTriangle& t, const EdgeAtBlock at[3], unsigned partial) {
    __m128i inside[4] = {_mm_set1_epi32(-1), _mm_set1_epi32(-1), _mm_set1_epi32(-1), _mm_set1_epi32(-1)};
    for (int i = 0; i < 3; ++i)
        if (partial & (1u << i))
            edgeMask4x4(reducedEdge(at[i].e0), -(t.edge[i].dcdx >> kFixedOrder), t.edge[i].dcdy >> kFixedOrder, inside);
    return packMask(inside);
}

// Depth test of a 4×4 block at tile-local (lx, ly) for the pixels in `mask`.
void depthTest4x4(const SetupTriangle& t, std::uint32_t id, int x, int y, int lx, int ly, unsigned mask,
                  TileBuffers& b) {
    const __m128 dx = _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f);
    const __m128 xs = _mm_add_ps(_mm_set1_ps(float(x)), dx);
    const __m128 zx = _mm_add_ps(_mm_set1_ps(t.z.a0), _mm_mul_ps(_mm_set1_ps(t.z.dadx), xs));
    const __m128i bits = _mm_setr_epi32(1, 2, 4, 8);
    const __m128i idv = _mm_set1_epi32(std::int32_t(id));
    for (int r = 0; r < 4; ++r, mask >>= 4) {
        if (!(mask & 0xF)) continue;
        b.rowCovered[(ly + r) >> 1] = 1;
        __m128 z = _mm_add_ps(zx, _mm_mul_ps(_mm_set1_ps(t.z.dady), _mm_set1_ps(float(y + r))));
        z = _mm_min_ps(_mm_max_ps(z, _mm_setzero_ps()), _mm_set1_ps(1.0f));
        __m128i zq = _mm_cvtps_epi32(_mm_mul_ps(z, _mm_set1_ps(16777215.0f)));
        __m128i lanes = _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(std::int32_t(mask & 0xF)), bits), bits);
        std::size_t at = std::size_t((ly + r) * kTileSize + lx);
        __m128i* depth = reinterpret_cast<__m128i*>(&b.depth[at]);
        __m128i* ids = reinterpret_cast<__m128i*>(&b.id[at]);
        __m128i d = _mm_load_si128(depth);
        __m128i pass = _mm_and_si128(lanes, _mm_cmplt_epi32(zq, d));
        _mm_store_si128(depth, _mm_or_si128(_mm_and_si128(pass, zq), _mm_andnot_si128(pass, d)));
        __m128i old = _mm_load_si128(ids);
        _mm_store_si128(ids, _mm_or_si128(_mm_and_si128(pass, idv), _mm_andnot_si128(pass, old)));
    }
}

void block4(const SetupTriangle& t, std::uint32_t id, int x, int y, int tileX, int tileY, TileBuffers& b) {
    EdgeAtBlock at[3];
    unsigned partial;
    Cover c = classify(t, x, y, 4, at, partial);
    if (c == Cover::None) return;
    unsigned mask = c == Cover::Full ? 0xFFFFu : coverage4x4(t, at, partial);
    if (mask) depthTest4x4(t, id, x, y, x - tileX, y - tileY, mask, b);
}

// The 4×4 blocks of a 16×16 block that lie in the triangle's bounds.
// `full`: the caller knows the triangle covers it whole.
void block16(const SetupTriangle& t, std::uint32_t id, int x, int y, int tileX, int tileY, TileBuffers& b, bool avx512,
             bool full) {
    EdgeAtBlock at[3];
    unsigned partial = 0;
    const Cover c = full ? Cover::Full : classify(t, x, y, 16, at, partial);
    if (c == Cover::None) return;
    std::uint32_t& blockMax = b.blockMax[((y - tileY) >> 4) * TileBuffers::kBlocksPerRow + ((x - tileX) >> 4)];
    if (regionHidden(t, x, y, 16, blockMax)) return;
    if (c == Cover::Full && avx512) {
        const int x0 = std::max(x, int(t.minX)), x1 = std::min(x + 15, int(t.maxX));
        const int y0 = std::max(y, int(t.minY)), y1 = std::min(y + 15, int(t.maxY));
        const std::uint32_t most = depthTestCoveredBlockAvx512(t, id, x, x0, x1, y0, y1, tileX, tileY, b);
        if (x0 == x && x1 == x + 15 && y0 == y && y1 == y + 15) blockMax = most; // every pixel tested
        return;
    }
    if (avx512) {
        const std::int64_t e0[3] = {at[0].e0, at[1].e0, at[2].e0};
        return rasterizePartialBlockAvx512(t, id, x, y, e0, partial, tileX, tileY, b);
    }
    int x0 = std::max(x, t.minX & ~3), x1 = std::min(x + 15, int(t.maxX));
    int y0 = std::max(y, t.minY & ~3), y1 = std::min(y + 15, int(t.maxY));
    for (int by = y0; by <= y1; by += 4)
        for (int bx = x0; bx <= x1; bx += 4) {
            if (c == Cover::Full) depthTest4x4(t, id, bx, by, bx - tileX, by - tileY, 0xFFFFu, b);
            else block4(t, id, bx, by, tileX, tileY, b);
        }
    // As the AVX-512 path tightens the bound, so that both skip the same blocks (and mark the
    // same rows covered).
    if (c == Cover::Full && x0 == x && x1 == x + 15 && y0 == y && y1 == y + 15) {
        std::uint32_t most = 0;
        for (int ly = y - tileY; ly < y - tileY + 16; ++ly)
            for (int lx = x - tileX; lx < x - tileX + 16; ++lx) most = std::max(most, b.depth[ly * kTileSize + lx]);
        blockMax = most;
    }
}

// Triangles within 16×16 pixels (llvmpipe's TRI_16): every edge value near them fits 32 bits,
// so each 4×4 block of the bounds is evaluated directly, without 64-bit classification.
void smallTriangle(const SetupTriangle& t, std::uint32_t id, int x0, int y0, int x1, int y1, int tileX, int tileY,
                   TileBuffers& b) {
    std::int32_t base[3], sx[3], sy[3];
    for (int i = 0; i < 3; ++i) {
        base[i] = reducedEdge(t.edge[i].c - std::int64_t(t.edge[i].dcdx) * x0 + std::int64_t(t.edge[i].dcdy) * y0);
        sx[i] = -(t.edge[i].dcdx >> kFixedOrder), sy[i] = t.edge[i].dcdy >> kFixedOrder;
    }
    for (int by = y0; by <= y1; by += 4)
        for (int bx = x0; bx <= x1; bx += 4) {
            __m128i inside[4] = {_mm_set1_epi32(-1), _mm_set1_epi32(-1), _mm_set1_epi32(-1), _mm_set1_epi32(-1)};
            for (int i = 0; i < 3; ++i) edgeMask4x4(base[i] + sx[i] * (bx - x0) + sy[i] * (by - y0), sx[i], sy[i], inside);
            if (unsigned mask = packMask(inside)) depthTest4x4(t, id, bx, by, bx - tileX, by - tileY, mask, b);
        }
}

} // namespace

bool regionHidden(const SetupTriangle& t, int x, int y, int size, std::uint32_t most) {
    if (most >= kDepthClear) return false; // nothing drawn there: only z ≥ 1 could be hidden, and fails anyway
    // z = (a0 + dadx·x) + dady·y at pixel (x, y) in float: its three roundings err by at most
    // 2^-24 of |a0| + |dadx·x| + |dady·y| each, so four times that bounds their sum.
    const double a0 = t.z.a0, dx = t.z.dadx, dy = t.z.dady, last = size - 1;
    const double least = a0 + dx * x + dy * y + std::min(0.0, dx * last) + std::min(0.0, dy * last);
    const double scale =
        std::abs(a0) + std::abs(dx) * (std::abs(double(x)) + size) + std::abs(dy) * (std::abs(double(y)) + size);
    const double low = least - scale * 0x1p-22;
    if (!(low > 0.0)) return false; // also NaN
    // clamped, × (2^24 − 1) in float (within 1 of the exact product), rounded: ≥ floor − 1
    const double bound = std::floor(std::min(low, 1.0) * 16777215.0) - 1.0;
    return bound >= double(most);
}

void clearTile(TileBuffers& buffers) {
    std::fill(std::begin(buffers.blockMax), std::end(buffers.blockMax), kDepthClear);
    std::fill(std::begin(buffers.depth), std::end(buffers.depth), kDepthClear);
    std::fill(std::begin(buffers.id), std::end(buffers.id), 0u);
    std::fill(std::begin(buffers.rowCovered), std::end(buffers.rowCovered), std::uint8_t(0));
}

namespace {

// clearCoveredRows with 64-byte stores: a full-frame tile's 32 KB took a twentieth of the
// shading's time by 16-byte stores and memset calls.
__attribute__((target("avx512f"))) void clearCoveredRowsAvx512(TileBuffers& buffers) {
    std::fill(std::begin(buffers.blockMax), std::end(buffers.blockMax), kDepthClear);
    const __m512i depth = _mm512_set1_epi32(std::int32_t(kDepthClear)), zero = _mm512_setzero_si512();
    for (int pair = 0; pair < kTileSize / 2; ++pair) {
        if (!buffers.rowCovered[pair]) continue;
        std::size_t at = std::size_t(pair) * 2 * kTileSize;
        for (std::size_t i = at; i < at + 2 * kTileSize; i += 16) {
            _mm512_store_si512(&buffers.depth[i], depth);
            _mm512_store_si512(&buffers.id[i], zero);
        }
        buffers.rowCovered[pair] = 0;
    }
}

} // namespace

// Only depthTest4x4 writes depth and ids, and it marks their row pairs first: clearing those
// rows restores clearTile's state at a cost proportional to what the tile covered.
void clearCoveredRows(TileBuffers& buffers) {
    if (avx512Available()) return clearCoveredRowsAvx512(buffers);
    std::fill(std::begin(buffers.blockMax), std::end(buffers.blockMax), kDepthClear);
    for (int pair = 0; pair < kTileSize / 2; ++pair) {
        if (!buffers.rowCovered[pair]) continue;
        std::size_t at = std::size_t(pair) * 2 * kTileSize;
        std::fill_n(&buffers.depth[at], 2 * kTileSize, kDepthClear);
        std::fill_n(&buffers.id[at], 2 * kTileSize, 0u);
        buffers.rowCovered[pair] = 0;
    }
}

bool startTileWithCoveringTriangle(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY, TileBuffers& b) {
    // rasterizeTriangle's whole-tile case on cleared buffers: no region is hidden (every bound is
    // the clear depth), so every block is depth-tested whole.
    if (t.small || t.minX > tileX || t.minY > tileY || t.maxX < tileX + kTileSize - 1 || t.maxY < tileY + kTileSize - 1)
        return false;
    EdgeAtBlock at[3];
    unsigned partial;
    if (classify(t, tileX, tileY, kTileSize, at, partial) != Cover::Full) return false;
    writeCoveringTriangleAvx512(t, id, tileX, tileY, b);
    return true;
}

std::uint32_t depthUnorm24(float z) {
    return std::uint32_t(_mm_cvtss_si32(_mm_set_ss(std::clamp(z, 0.0f, 1.0f) * 16777215.0f)));
}

void rasterizeTriangle(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY, TileBuffers& b) {
    rasterizeTriangle(t, id, tileX, tileY, b, avx2Available());
}

void rasterizeTriangle(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY, TileBuffers& b, bool avx2,
                       bool avx512) {
    if (t.small && avx512) return rasterizeSmallTriangleAvx512(t, id, tileX, tileY, b);
    if (t.small && avx2) return rasterizeSmallTriangleAvx2(t, id, tileX, tileY, b);
    if (t.small) {
        int x0 = std::max(tileX, t.minX & ~3), x1 = std::min(tileX + kTileSize - 1, int(t.maxX));
        int y0 = std::max(tileY, t.minY & ~3), y1 = std::min(tileY + kTileSize - 1, int(t.maxY));
        return smallTriangle(t, id, x0, y0, x1, y1, tileX, tileY, b);
    }
    int x0 = std::max(tileX, t.minX & ~15), x1 = std::min(tileX + kTileSize - 1, int(t.maxX));
    int y0 = std::max(tileY, t.minY & ~15), y1 = std::min(tileY + kTileSize - 1, int(t.maxY));
    // A triangle over the whole tile: one depth bound and one classification for its 16 blocks
    // (a full-frame layer behind the others is skipped at once).
    bool full = false;
    if (x0 == tileX && y0 == tileY && x1 == tileX + kTileSize - 1 && y1 == tileY + kTileSize - 1) {
        const std::uint32_t most = *std::max_element(std::begin(b.blockMax), std::end(b.blockMax));
        if (regionHidden(t, tileX, tileY, kTileSize, most)) return;
        EdgeAtBlock at[3];
        unsigned partial;
        full = classify(t, tileX, tileY, kTileSize, at, partial) == Cover::Full;
    }
    for (int y = y0; y <= y1; y += 16)
        for (int x = x0; x <= x1; x += 16) block16(t, id, x, y, tileX, tileY, b, avx512, full);
}

} // namespace phong::soft
