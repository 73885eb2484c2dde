// Rasterizer for 4× multisampling: a triangle's 4 samples at once, over regions of quads
// (MsaaRegion) that its bounds or a 16×16 block test give; the region's depth test with
// AVX-512 (rasterizer_msaa_avx512.cpp) or, here, with SSE2.
//
// A sample's reduced edge value differs from sample 0's by a constant: E_s − E_0 at any pixel is
// the sample's offset term, and the pixel steps (multiples of 256) leave the low 8 bits that the
// reduction drops untouched, so (E_s − 1) >> 8 − (E_0 − 1) >> 8 is the same at every pixel. z is
// (a0_s + dadx·x) + dady·y in that order, with a0_s from atSample: the values atSample's
// triangle gives the single-sample rasterizer, bit for bit.
#include "soft/rasterizer_msaa.hpp"

#include "soft/fragment_stage.hpp" // avx512Available

#include <algorithm>
#include <cstdlib>
#include <immintrin.h>
#include <iterator>

namespace phong::soft {

namespace {

constexpr std::uint32_t kDepthClear = (1u << 24) - 1;

// Sample s's offset of edge e's constant (dcdx, dcdy are scaled by 256; the offsets are in 1/256 px).
std::int64_t edgeOffset(const EdgeFunction& e, int s) {
    const SampleOffset o = kSampleOffsets[s];
    return -std::int64_t(e.dcdx >> kFixedOrder) * o.x + std::int64_t(e.dcdy >> kFixedOrder) * o.y;
}

float sampleA0(const Plane& z, int s) {
    const SampleOffset o = kSampleOffsets[s];
    return z.a0 + (z.dadx * (float(o.x) / float(kFixedOne)) + z.dady * (float(o.y) / float(kFixedOne)));
}

// An edge that accepts a whole region: never negative, never stepped.
constexpr std::int32_t kAccepts = 1 << 30;

} // namespace

void clearTile(MsaaTileBuffers& buffers) {
    std::fill(std::begin(buffers.depth), std::end(buffers.depth), kDepthClear);
    std::fill(std::begin(buffers.id), std::end(buffers.id), 0u);
    std::fill(std::begin(buffers.rowCovered), std::end(buffers.rowCovered), std::uint8_t(0));
}

namespace {

// clearCoveredRows with 64-byte stores, as rasterizer.cpp's for a single-sample tile.
__attribute__((target("avx512f"))) void clearCoveredRowsAvx512(MsaaTileBuffers& buffers) {
    constexpr std::size_t kPerPair = 16 * MsaaTileBuffers::kQuadsPerRow;
    const __m512i depth = _mm512_set1_epi32(std::int32_t(kDepthClear)), zero = _mm512_setzero_si512();
    for (int pair = 0; pair < kTileSize / 2; ++pair) {
        if (!buffers.rowCovered[pair]) continue;
        for (std::size_t i = kPerPair * std::size_t(pair); i < kPerPair * std::size_t(pair + 1); i += 16) {
            _mm512_store_si512(&buffers.depth[i], depth);
            _mm512_store_si512(&buffers.id[i], zero);
        }
        buffers.rowCovered[pair] = 0;
    }
}

} // namespace

// Only the rasterizer writes depth and ids, and it marks their row pairs: clearing those
// restores clearTile's state at a cost proportional to what the tile covered.
void clearCoveredRows(MsaaTileBuffers& buffers) {
    if (avx512Available()) return clearCoveredRowsAvx512(buffers);
    constexpr std::size_t kPerPair = 16 * MsaaTileBuffers::kQuadsPerRow;
    for (int pair = 0; pair < kTileSize / 2; ++pair) {
        if (!buffers.rowCovered[pair]) continue;
        std::fill_n(&buffers.depth[kPerPair * std::size_t(pair)], kPerPair, kDepthClear);
        std::fill_n(&buffers.id[kPerPair * std::size_t(pair)], kPerPair, 0u);
        buffers.rowCovered[pair] = 0;
    }
}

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
    }
    return out;
}

namespace {

// The lanes (4s + i) of a quad's pixels inside the triangle's bounds, from the pixel (x, y) of
// its first.
std::uint32_t boundsLanes(const SetupTriangle& t, int x, int y) {
    std::uint32_t pixels = 0;
    for (int i = 0; i < 4; ++i) {
        const int px = x + (i & 1), py = y + (i >> 1);
        if (px >= t.minX && px <= t.maxX && py >= t.minY && py <= t.maxY) pixels |= 1u << i;
    }
    return pixels * 0x1111u; // the pixel's lane at every sample
}

// The region's depth test with SSE2: per quad, a vector per sample (its 4 pixels), the same
// integer and float operations as the AVX-512 lanes.
void rasterizeRegion(const SetupTriangle& t, const MsaaRegion& r, std::uint32_t id, int tileX, int tileY,
                     MsaaTileBuffers& b) {
    const __m128i idv = _mm_set1_epi32(std::int32_t(id));
    const __m128 dx = _mm_setr_ps(0, 1, 0, 1), dy = _mm_setr_ps(0, 0, 1, 1);
    const __m128i bits = _mm_setr_epi32(1, 2, 4, 8);
    // Sample s's edge values at quad (qx0, qy0)'s 4 pixels.
    __m128i first[3][kMsaaSamples];
    for (int i = 0; i < 3; ++i)
        for (int s = 0; s < kMsaaSamples; ++s) {
            const std::int32_t e = r.edges.base[i] + r.edges.delta[i][s];
            first[i][s] = _mm_setr_epi32(e, e + r.sx[i], e + r.sy[i], e + r.sx[i] + r.sy[i]);
        }
    for (int qy = r.qy0; qy <= r.qy1; ++qy) {
        const int y = tileY + 2 * qy;
        const __m128 zy = _mm_mul_ps(_mm_set1_ps(t.z.dady), _mm_add_ps(_mm_set1_ps(float(y)), dy));
        bool covered = false;
        for (int qx = r.qx0; qx <= r.qx1; ++qx) {
            const int x = tileX + 2 * qx;
            const std::uint32_t lanes = boundsLanes(t, x, y);
            if (!lanes) continue;
            const __m128 xs = _mm_add_ps(_mm_set1_ps(float(x)), dx);
            const std::size_t at = MsaaTileBuffers::quadAt(2 * qx, 2 * qy);
            for (int s = 0; s < kMsaaSamples; ++s) {
                __m128i inside = _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(std::int32_t(lanes >> 4 * s)), bits), bits);
                if (r.testEdges)
                    for (int i = 0; i < 3; ++i) {
                        const __m128i e = _mm_add_epi32(first[i][s], _mm_set1_epi32(2 * (qx - r.qx0) * r.sx[i] +
                                                                                    2 * (qy - r.qy0) * r.sy[i]));
                        inside = _mm_andnot_si128(_mm_srai_epi32(e, 31), inside);
                    }
                if (_mm_movemask_epi8(inside) == 0) continue;
                covered = true;
                __m128 z = _mm_add_ps(_mm_add_ps(_mm_set1_ps(r.edges.a0[s]), _mm_mul_ps(_mm_set1_ps(t.z.dadx), xs)), zy);
                z = _mm_min_ps(_mm_max_ps(z, _mm_setzero_ps()), _mm_set1_ps(1.0f));
                const __m128i zq = _mm_cvtps_epi32(_mm_mul_ps(z, _mm_set1_ps(16777215.0f)));
                __m128i* depth = reinterpret_cast<__m128i*>(&b.depth[at + 4 * std::size_t(s)]);
                __m128i* ids = reinterpret_cast<__m128i*>(&b.id[at + 4 * std::size_t(s)]);
                const __m128i d = _mm_load_si128(depth);
                const __m128i pass = _mm_and_si128(inside, _mm_cmplt_epi32(zq, d)); // LESS
                _mm_store_si128(depth, _mm_or_si128(_mm_and_si128(pass, zq), _mm_andnot_si128(pass, d)));
                const __m128i old = _mm_load_si128(ids);
                _mm_store_si128(ids, _mm_or_si128(_mm_and_si128(pass, idv), _mm_andnot_si128(pass, old)));
            }
        }
        if (covered) b.rowCovered[qy] = 1;
    }
}

// The region of tile-local pixels [x0, x1] × [y0, y1] (in the triangle's bounds), by quads,
// testing the edges in `edges` (a bit each).
MsaaRegion regionOf(const SetupTriangle& t, int x0, int x1, int y0, int y1, int tileX, int tileY, unsigned edges) {
    MsaaRegion r;
    r.qx0 = (x0 - tileX) >> 1, r.qx1 = (x1 - tileX) >> 1, r.qy0 = (y0 - tileY) >> 1, r.qy1 = (y1 - tileY) >> 1;
    r.edges = sampleEdges(t, tileX + 2 * r.qx0, tileY + 2 * r.qy0);
    r.testEdges = edges != 0;
    for (int i = 0; i < 3; ++i) {
        r.sx[i] = -(t.edge[i].dcdx >> kFixedOrder), r.sy[i] = t.edge[i].dcdy >> kFixedOrder;
        if (edges & (1u << i)) continue;
        r.edges.base[i] = kAccepts, r.sx[i] = r.sy[i] = 0;
        std::fill(std::begin(r.edges.delta[i]), std::end(r.edges.delta[i]), 0);
    }
    return r;
}

// The edges over pixels [x0, x1] × [y0, y1] at every sample: -1 if one rejects them all, else
// a bit per edge that some sample of them lies outside of.
int crossingEdges(const SetupTriangle& t, int x0, int x1, int y0, int y1) {
    unsigned crossing = 0;
    for (int i = 0; i < 3; ++i) {
        const EdgeFunction& f = t.edge[i];
        const std::int64_t e0 = f.c - std::int64_t(f.dcdx) * x0 + std::int64_t(f.dcdy) * y0;
        const std::int64_t stepX = -std::int64_t(f.dcdx) * (x1 - x0), stepY = std::int64_t(f.dcdy) * (y1 - y0);
        std::int64_t lo = edgeOffset(f, 0), hi = lo;
        for (int s = 1; s < kMsaaSamples; ++s) lo = std::min(lo, edgeOffset(f, s)), hi = std::max(hi, edgeOffset(f, s));
        const std::int64_t min = e0 + std::min<std::int64_t>(stepX, 0) + std::min<std::int64_t>(stepY, 0) + lo;
        const std::int64_t max = e0 + std::max<std::int64_t>(stepX, 0) + std::max<std::int64_t>(stepY, 0) + hi;
        if (max <= 0) return -1; // inside is E > 0
        if (min <= 0) crossing |= 1u << i;
    }
    return int(crossing);
}

} // namespace

void rasterizeTriangleMsaa(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY, MsaaTileBuffers& b,
                           bool avx512) {
    const int x0 = std::max(tileX, int(t.minX)), x1 = std::min(tileX + kTileSize - 1, int(t.maxX));
    const int y0 = std::max(tileY, int(t.minY)), y1 = std::min(tileY + kTileSize - 1, int(t.maxY));
    if (x0 > x1 || y0 > y1) return;
    const auto run = [&](const MsaaRegion& r) {
        if (avx512) detail::rasterizeRegionMsaaAvx512(t, r, id, tileX, tileY, b);
        else rasterizeRegion(t, r, id, tileX, tileY, b);
    };
    if (onePassFits(t)) {
        if (avx512) return detail::rasterizeSmallTriangleMsaaAvx512(t, id, tileX, tileY, b);
        return run(regionOf(t, x0, x1, y0, y1, tileX, tileY, 7u));
    }
    // Larger triangles by 16×16 blocks: in 64 bits, the edges that reject a block (it is
    // skipped) or accept all of it (not evaluated); 32 bits suffice for those that cross it.
    for (int by = y0 & ~15; by <= y1; by += 16)
        for (int bx = x0 & ~15; bx <= x1; bx += 16) {
            const int rx0 = std::max(bx, x0), rx1 = std::min(bx + 15, x1);
            const int ry0 = std::max(by, y0), ry1 = std::min(by + 15, y1);
            const int crossing = crossingEdges(t, rx0, rx1, ry0, ry1);
            if (crossing >= 0) run(regionOf(t, rx0, rx1, ry0, ry1, tileX, tileY, unsigned(crossing)));
        }
}

} // namespace phong::soft
