// Rasterizer for 4× multisampling, AVX-512 part (issue 17): a region's quads (MsaaRegion), each
// quad's 16 samples one vector — its edges, z and depth test at once, one aligned load and two
// masked stores (MsaaTileBuffers' layout). Compiled alone with the AVX-512 flags and no FMA
// contraction; rasterizer_msaa.cpp calls it only where avx512Available().
//
// Consumes: a SetupTriangle (set up by setupTriangleMsaa) and a region of its tile's quads.
// Produces: the same depth, ids and covered row pairs as rasterizer_msaa.cpp's SSE2 region, bit
//           for bit: the same integer edge values, z = (a0_s + dadx·x) + dady·y in that order.
#include "soft/rasterizer_msaa.hpp"

#if !defined(__AVX512F__)
#error "rasterizer_msaa_avx512.cpp must be compiled with -mavx512f"
#endif

#include <algorithm>
#include <immintrin.h>

namespace phong::soft {

namespace {

// A quad's lanes 4s + i: pixel i's column (i & 1) and row (i >> 1), and its sample s.
constexpr __mmask16 kRightPixels = 0xAAAA, kLowerPixels = 0xCCCC;
constexpr __mmask16 kLeftPixels = 0x5555, kUpperPixels = 0x3333;

// The 4 values of v, one per sample, each in its sample's 4 lanes.
__m512i perSample(const std::int32_t v[kMsaaSamples]) {
    const __m512i sample = _mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3);
    return _mm512_permutexvar_epi32(sample, _mm512_castsi128_si512(_mm_loadu_si128(reinterpret_cast<const __m128i*>(v))));
}
__m512 perSample(const float v[kMsaaSamples]) {
    const __m512i sample = _mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3);
    return _mm512_permutexvar_ps(sample, _mm512_castps128_ps512(_mm_loadu_ps(v)));
}

// The lanes of a quad's pixels whose column (from x) or row (from y) lies in the bounds.
__mmask16 columnLanes(const SetupTriangle& t, int x) {
    return __mmask16((x >= t.minX && x <= t.maxX ? kLeftPixels : 0) |
                     (x + 1 >= t.minX && x + 1 <= t.maxX ? kRightPixels : 0));
}
__mmask16 rowLanes(const SetupTriangle& t, int y) {
    return __mmask16((y >= t.minY && y <= t.maxY ? kUpperPixels : 0) |
                     (y + 1 >= t.minY && y + 1 <= t.maxY ? kLowerPixels : 0));
}

// A region is at most the bounds of a triangle onePassFits takes, 32 px from any column: 17 quads.
constexpr int kMaxRegionQuads = 17;

// A region's values at its first quad, lane by lane: each edge's (sample 0's value at the quad's
// first pixel, plus the sample's constant, plus a step right and a step up where the pixel is),
// the reduced steps per pixel, and a0_s.
struct Lanes {
    __m512i edge[3];
    std::int32_t sx[3], sy[3];
    __m512 a0;
};

Lanes lanesOf(const MsaaRegion& r) {
    Lanes l;
    for (int i = 0; i < 3; ++i) {
        __m512i e = _mm512_add_epi32(_mm512_set1_epi32(r.edges.base[i]), perSample(r.edges.delta[i]));
        e = _mm512_mask_add_epi32(e, kRightPixels, e, _mm512_set1_epi32(r.sx[i]));
        l.edge[i] = _mm512_mask_add_epi32(e, kLowerPixels, e, _mm512_set1_epi32(r.sy[i]));
        l.sx[i] = r.sx[i], l.sy[i] = r.sy[i];
    }
    l.a0 = perSample(r.edges.a0);
    return l;
}

template <bool kEdges>
void rasterizeQuads(const SetupTriangle& t, const Lanes& l, int qx0, int qx1, int qy0, int qy1, std::uint32_t id,
                    int tileX, int tileY, MsaaTileBuffers& b) {
    const int quads = qx1 - qx0 + 1, x0 = tileX + 2 * qx0;
    __m512i rowEdge[3], stepX[3], stepY[3];
    for (int i = 0; i < 3; ++i) {
        rowEdge[i] = l.edge[i];
        stepX[i] = _mm512_set1_epi32(2 * l.sx[i]);
        stepY[i] = _mm512_set1_epi32(2 * l.sy[i]);
    }
    // a0_s + dadx·x at each quad's 16 samples (the first sum of z's order), column by column.
    const __m512 dx = _mm512_setr_ps(0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1);
    const __m512 dy = _mm512_setr_ps(0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1);
    const __m512 a0 = l.a0, dadx = _mm512_set1_ps(t.z.dadx);
    __m512 zx[kMaxRegionQuads];
    for (int k = 0; k < quads; ++k)
        zx[k] = _mm512_add_ps(a0, _mm512_mul_ps(dadx, _mm512_add_ps(_mm512_set1_ps(float(x0 + 2 * k)), dx)));
    const __mmask16 firstColumn = columnLanes(t, x0), lastColumn = columnLanes(t, x0 + 2 * (quads - 1));
    const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f), unorm24 = _mm512_set1_ps(16777215.0f);
    const __m512i idv = _mm512_set1_epi32(std::int32_t(id)), none = _mm512_setzero_si512();

    for (int qy = qy0; qy <= qy1; ++qy) {
        const int y = tileY + 2 * qy;
        const __mmask16 rows = rowLanes(t, y);
        const __m512 zy = _mm512_mul_ps(_mm512_set1_ps(t.z.dady), _mm512_add_ps(_mm512_set1_ps(float(y)), dy));
        __m512i e0 = rowEdge[0], e1 = rowEdge[1], e2 = rowEdge[2];
        const std::size_t at = MsaaTileBuffers::quadAt(2 * qx0, 2 * qy);
        __mmask16 covered = 0;
        // No branch on a quad the triangle misses (as good as random on small triangles): its
        // masked stores store nothing. The first and last quads of the row are peeled off, with
        // their columns' lanes.
        const auto quad = [&](int k, __mmask16 inside) __attribute__((always_inline)) {
            if constexpr (kEdges) { // inside where no edge value is negative (the sign of their OR)
                inside = _mm512_mask_cmpge_epi32_mask(inside, _mm512_ternarylogic_epi32(e0, e1, e2, 0xFE), none);
                e0 = _mm512_add_epi32(e0, stepX[0]);
                e1 = _mm512_add_epi32(e1, stepX[1]);
                e2 = _mm512_add_epi32(e2, stepX[2]);
            }
            covered = __mmask16(covered | inside);
            __m512 z = _mm512_add_ps(zx[k], zy);
            z = _mm512_min_ps(_mm512_max_ps(z, zero), one);
            const __m512i zq = _mm512_cvtps_epi32(_mm512_mul_ps(z, unorm24));
            std::uint32_t* depth = &b.depth[at + 16 * std::size_t(k)];
            const __mmask16 pass = _mm512_mask_cmplt_epi32_mask(inside, zq, _mm512_load_si512(depth)); // LESS
            _mm512_mask_store_epi32(depth, pass, zq);
            _mm512_mask_store_epi32(&b.id[at + 16 * std::size_t(k)], pass, idv);
        };
        if (quads == 1) {
            quad(0, rows & firstColumn & lastColumn);
        } else {
            quad(0, rows & firstColumn);
            for (int k = 1; k < quads - 1; ++k) quad(k, rows);
            quad(quads - 1, rows & lastColumn);
        }
        if (covered) b.rowCovered[qy] = 1;
        for (int i = 0; i < 3; ++i) rowEdge[i] = _mm512_add_epi32(rowEdge[i], stepY[i]);
    }
}

} // namespace

void detail::rasterizeRegionMsaaAvx512(const SetupTriangle& t, const MsaaRegion& r, std::uint32_t id, int tileX,
                                       int tileY, MsaaTileBuffers& b) {
    const Lanes l = lanesOf(r);
    if (r.testEdges) rasterizeQuads<true>(t, l, r.qx0, r.qx1, r.qy0, r.qy1, id, tileX, tileY, b);
    else rasterizeQuads<false>(t, l, r.qx0, r.qx1, r.qy0, r.qy1, id, tileX, tileY, b);
}

// regionOf's values for the whole bounds, straight into lanes, in 32 bits: E at pixel (x, y) is
// c − dcdx·x + dcdy·y with dcdx, dcdy multiples of 256, so with q = c >> 8 and ρ = c & 255,
// reduced(E + o_s) = (q + sx·x + sy·y) + ((ρ + o_s − 1) >> 8) — the first sum wraps as the
// steps do, the second is the sample's constant.
void detail::rasterizeSmallTriangleMsaaAvx512(const SetupTriangle& t, std::uint32_t id, int tileX, int tileY,
                                              MsaaTileBuffers& b) {
    const int x0 = std::max(tileX, int(t.minX)), x1 = std::min(tileX + kTileSize - 1, int(t.maxX));
    const int y0 = std::max(tileY, int(t.minY)), y1 = std::min(tileY + kTileSize - 1, int(t.maxY));
    if (x0 > x1 || y0 > y1) return;
    const int qx0 = (x0 - tileX) >> 1, qy0 = (y0 - tileY) >> 1;
    const std::uint32_t ox = std::uint32_t(tileX + 2 * qx0), oy = std::uint32_t(tileY + 2 * qy0);
    // Sample s's offset in 1/256 px in its 4 lanes, as integers and as fractions of a pixel.
    const __m512i offX = _mm512_setr_epi32(-32, -32, -32, -32, 96, 96, 96, 96, -96, -96, -96, -96, 32, 32, 32, 32);
    const __m512i offY = _mm512_setr_epi32(-96, -96, -96, -96, -32, -32, -32, -32, 32, 32, 32, 32, 96, 96, 96, 96);
    Lanes l;
    for (int i = 0; i < 3; ++i) {
        const EdgeFunction& f = t.edge[i];
        const std::int32_t sx = -(f.dcdx >> kFixedOrder), sy = f.dcdy >> kFixedOrder;
        const std::uint32_t q = std::uint32_t(f.c >> kFixedOrder) + std::uint32_t(sx) * ox + std::uint32_t(sy) * oy;
        const __m512i offset = _mm512_add_epi32(_mm512_mullo_epi32(_mm512_set1_epi32(sx), offX),
                                                _mm512_mullo_epi32(_mm512_set1_epi32(sy), offY));
        const __m512i sample = _mm512_srai_epi32(
            _mm512_add_epi32(offset, _mm512_set1_epi32(std::int32_t(f.c & (kFixedOne - 1)) - 1)), kFixedOrder);
        __m512i e = _mm512_add_epi32(sample, _mm512_set1_epi32(std::int32_t(q)));
        e = _mm512_mask_add_epi32(e, kRightPixels, e, _mm512_set1_epi32(sx));
        l.edge[i] = _mm512_mask_add_epi32(e, kLowerPixels, e, _mm512_set1_epi32(sy));
        l.sx[i] = sx, l.sy[i] = sy;
    }
    // sampleA0: a0 + (dadx · o.x/256 + dady · o.y/256), in that order.
    const __m512 scale = _mm512_set1_ps(1.0f / float(kFixedOne));
    const __m512 fx = _mm512_mul_ps(_mm512_cvtepi32_ps(offX), scale), fy = _mm512_mul_ps(_mm512_cvtepi32_ps(offY), scale);
    l.a0 = _mm512_add_ps(_mm512_set1_ps(t.z.a0), _mm512_add_ps(_mm512_mul_ps(_mm512_set1_ps(t.z.dadx), fx),
                                                               _mm512_mul_ps(_mm512_set1_ps(t.z.dady), fy)));
    rasterizeQuads<true>(t, l, qx0, (x1 - tileX) >> 1, qy0, (y1 - tileY) >> 1, id, tileX, tileY, b);
}

} // namespace phong::soft
