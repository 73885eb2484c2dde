// Triangle setup, AVX-512 part: setup_avx2.cpp's 8-lane setup 16 triangles wide, in __m512
// vectors with __mmask16 lane masks. Compiled alone with the AVX-512 flags and no FMA
// contraction (every float rounds as the scalar code's); primitive assembly calls it only
// where avx512Available().
//
// Consumes: 16 triangles' window-space vertices (the first `count` of them real), the cull
//           mode and the framebuffer size.
// Produces: for each of those lanes setupTriangle (or setupTriangleMsaa) would keep, the same
//           SetupTriangle and vertex order, bit for bit (setup_test.cpp compares them on random
//           and degenerate input), by setup_avx2.cpp's operations lane by lane:
//   - the snap and range test are the same float operations;
//   - the 64-bit products (area, the edge constants c, E at the bounds' corner) are formed in
//     doubles, where they are exact: operands below 2^23 and 2^31, products below 2^48;
//   - the pixel-centre test of small bounds steps the same reduced 32-bit edge values;
//   - the z plane is planeSetup + makePlane's float operations in the same order.
// A dense mesh spent ~12 % of its frame in the 8-lane setup: 16 lanes halve the vector
// instructions and the per-batch branches; lane masks replace AVX2's blends and movemasks.
#include "soft/setup.hpp"
#include "soft/setup_lanes.hpp"

#if !defined(__AVX512F__) || !defined(__AVX512DQ__)
#error "setup_avx512.cpp must be compiled with the AVX-512 flags"
#endif

#include <cstddef>
#include <cstring>
#include <immintrin.h>

namespace phong::soft {

namespace {

// x, y and z of one vertex of the 16 triangles, one triangle per lane: vector i holds
// triangles i, 4 + i, 8 + i, 12 + i in its 128-bit quarters, transposed 4×4 within each.
void lanes(const glm::vec4 (*window)[3], int vertex, __m512& x, __m512& y, __m512& z) {
    __m512 r[4];
    for (int i = 0; i < 4; ++i) {
        r[i] = _mm512_castps128_ps512(_mm_loadu_ps(&window[i][vertex].x));
        r[i] = _mm512_insertf32x4(r[i], _mm_loadu_ps(&window[4 + i][vertex].x), 1);
        r[i] = _mm512_insertf32x4(r[i], _mm_loadu_ps(&window[8 + i][vertex].x), 2);
        r[i] = _mm512_insertf32x4(r[i], _mm_loadu_ps(&window[12 + i][vertex].x), 3);
    }
    const __m512 xy01 = _mm512_unpacklo_ps(r[0], r[1]), xy23 = _mm512_unpacklo_ps(r[2], r[3]);
    const __m512 zw01 = _mm512_unpackhi_ps(r[0], r[1]), zw23 = _mm512_unpackhi_ps(r[2], r[3]);
    x = _mm512_shuffle_ps(xy01, xy23, _MM_SHUFFLE(1, 0, 1, 0));
    y = _mm512_shuffle_ps(xy01, xy23, _MM_SHUFFLE(3, 2, 3, 2));
    z = _mm512_shuffle_ps(zw01, zw23, _MM_SHUFFLE(1, 0, 1, 0));
}

// Vertices 0 and 1 of v swapped in the lanes of `mask`.
void swapWhere(__mmask16 mask, __m512i v[3]) {
    const __m512i v0 = _mm512_mask_blend_epi32(mask, v[0], v[1]);
    v[1] = _mm512_mask_blend_epi32(mask, v[1], v[0]), v[0] = v0;
}
void swapWhere(__mmask16 mask, __m512 v[3]) {
    const __m512 v0 = _mm512_mask_blend_ps(mask, v[0], v[1]);
    v[1] = _mm512_mask_blend_ps(mask, v[1], v[0]), v[0] = v0;
}

// Exact int32 × int32 products and their differences, 8 lanes at a time in doubles.
struct Wide {
    __m512d lo, hi; // lanes 0–7, 8–15
};
Wide wide(__m512i v) {
    return {_mm512_cvtepi32_pd(_mm512_castsi512_si256(v)), _mm512_cvtepi32_pd(_mm512_extracti64x4_epi64(v, 1))};
}
Wide mul(Wide a, Wide b) { return {_mm512_mul_pd(a.lo, b.lo), _mm512_mul_pd(a.hi, b.hi)}; }
Wide sub(Wide a, Wide b) { return {_mm512_sub_pd(a.lo, b.lo), _mm512_sub_pd(a.hi, b.hi)}; }
Wide add(Wide a, Wide b) { return {_mm512_add_pd(a.lo, b.lo), _mm512_add_pd(a.hi, b.hi)}; }
// + 1 in the lanes of `mask`.
Wide addOne(Wide a, __mmask16 mask) {
    const __m512d one = _mm512_set1_pd(1.0);
    return {_mm512_mask_add_pd(a.lo, __mmask8(mask), a.lo, one),
            _mm512_mask_add_pd(a.hi, __mmask8(mask >> 8), a.hi, one)};
}
// Lanes where the (exact, integral) value compares with 0: _CMP_LT_OQ etc.
template <int Cmp> __mmask16 compareZero(Wide w) {
    const __m512d zero = _mm512_setzero_pd();
    return _mm512_kunpackb(_mm512_cmp_pd_mask(w.hi, zero, Cmp), _mm512_cmp_pd_mask(w.lo, zero, Cmp));
}
// (E − 1) >> 8 of exact integral doubles, as int32 (meaningful where it fits, i.e. small bounds).
__m512i reduced(Wide e) {
    const __m512d one = _mm512_set1_pd(1.0), scale = _mm512_set1_pd(1.0 / 256.0);
    constexpr int kFloor = _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC;
    const __m256i lo =
        _mm512_cvttpd_epi32(_mm512_roundscale_pd(_mm512_mul_pd(_mm512_sub_pd(e.lo, one), scale), kFloor));
    const __m256i hi =
        _mm512_cvttpd_epi32(_mm512_roundscale_pd(_mm512_mul_pd(_mm512_sub_pd(e.hi, one), scale), kFloor));
    return _mm512_inserti64x4(_mm512_castsi256_si512(lo), hi, 1);
}

// A record's first 64 bytes, {c, dcdx, dcdy} of each edge and {z plane, minX, minY}, lie in
// 16-byte pieces; each kept record is written with 4 such stores and 3 more (maxX and maxY,
// front, small) instead of one a field or pair of fields: stores into the chunk's fresh
// memory, which the 16 lanes' setup spends much of its time waiting on.
static_assert(sizeof(EdgeFunction) == 16 && offsetof(SetupTriangle, minX) == offsetof(SetupTriangle, z) + 12 &&
              offsetof(SetupTriangle, maxX) == offsetof(SetupTriangle, z) + 16);
struct Records {
    alignas(64) std::int64_t edges[3][16][2]; // [edge][lane]: c, dcdx | dcdy << 32
    alignas(64) std::int32_t head[4][16];     // [lane & 3]: lanes 0–3 of lane >> 2's z, minX | minY << 16
    alignas(64) std::int32_t tail[16];        // maxX | maxY << 16

    void build(const __m512i dcdx[3], const __m512i dcdy[3], const Wide c[3], __m512 a0, __m512 dadx, __m512 dady,
               __m512i bx0, __m512i by0, __m512i bx1, __m512i by1) {
        const __m512i first = _mm512_set_epi64(11, 3, 10, 2, 9, 1, 8, 0),
                      second = _mm512_set_epi64(15, 7, 14, 6, 13, 5, 12, 4);
        for (int i = 0; i < 3; ++i) {
            const __m512i dx = _mm512_slli_epi32(dcdx[i], kFixedOrder), dy = _mm512_slli_epi32(dcdy[i], kFixedOrder);
            for (int half = 0; half < 2; ++half) {
                const __m256i dxh = half ? _mm512_extracti64x4_epi64(dx, 1) : _mm512_castsi512_si256(dx);
                const __m256i dyh = half ? _mm512_extracti64x4_epi64(dy, 1) : _mm512_castsi512_si256(dy);
                const __m512i pairs =
                    _mm512_or_si512(_mm512_cvtepu32_epi64(dxh), _mm512_slli_epi64(_mm512_cvtepu32_epi64(dyh), 32));
                const __m512i cs = _mm512_cvttpd_epi64(half ? c[i].hi : c[i].lo); // exact: integral, below 2^63
                _mm512_store_si512(edges[i][8 * half], _mm512_permutex2var_epi64(cs, first, pairs));
                _mm512_store_si512(edges[i][8 * half + 4], _mm512_permutex2var_epi64(cs, second, pairs));
            }
        }
        const __m512i low = _mm512_set1_epi32(0xFFFF);
        const __m512 minXY =
            _mm512_castsi512_ps(_mm512_or_si512(_mm512_and_si512(bx0, low), _mm512_slli_epi32(by0, 16)));
        _mm512_store_si512(tail, _mm512_or_si512(_mm512_and_si512(bx1, low), _mm512_slli_epi32(by1, 16)));
        // 4×4 transposes within 128-bit lanes: head[k]'s lane j is the record of lane 4j + k.
        const __m512 a01 = _mm512_unpacklo_ps(a0, dadx), a23 = _mm512_unpacklo_ps(dady, minXY);
        const __m512 b01 = _mm512_unpackhi_ps(a0, dadx), b23 = _mm512_unpackhi_ps(dady, minXY);
        const auto pd = [](__m512 v) { return _mm512_castps_pd(v); };
        _mm512_store_pd(head[0], _mm512_unpacklo_pd(pd(a01), pd(a23)));
        _mm512_store_pd(head[1], _mm512_unpackhi_pd(pd(a01), pd(a23)));
        _mm512_store_pd(head[2], _mm512_unpacklo_pd(pd(b01), pd(b23)));
        _mm512_store_pd(head[3], _mm512_unpackhi_pd(pd(b01), pd(b23)));
    }

    // The kept lanes' records at out[0], out[1], … and their vertex orders.
    void write(unsigned keep, unsigned front, unsigned small, SetupTriangle* out, int order[16][3]) const {
        for (unsigned bits = keep; bits; bits &= bits - 1, ++out) {
            const int t = __builtin_ctz(bits);
            auto* bytes = reinterpret_cast<unsigned char*>(out);
            for (int i = 0; i < 3; ++i) std::memcpy(&out->edge[i], edges[i][t], 16);
            std::memcpy(bytes + offsetof(SetupTriangle, z), &head[t & 3][4 * (t >> 2)], 16);
            std::memcpy(bytes + offsetof(SetupTriangle, maxX), &tail[t], 4);
            const int isFront = (front >> t) & 1;
            out->front = std::uint8_t(isFront);
            out->small = std::uint8_t((small >> t) & 1u);
            order[t][0] = isFront, order[t][1] = 1 - isFront, order[t][2] = 2;
        }
    }
};

// The lanes whose bounds of at most 16 pixels hold a pixel centre the triangle covers
// (setup.cpp: coversAPixelCentre), every lane stepping its own w × h pixels in row order.
[[gnu::always_inline]] inline __mmask16 coverAPixelCentre(__mmask16 tested, const __m512i dcdx[3],
                                                          const __m512i dcdy[3], const Wide c[3], __m512i bx0,
                                                          __m512i by0, __m512i w, __m512i pixels) {
    __m512i e[3], rowStart[3], sx[3];
    for (int i = 0; i < 3; ++i) {
        const Wide corner = add(sub(c[i], mul(wide(_mm512_slli_epi32(dcdx[i], kFixedOrder)), wide(bx0))),
                                mul(wide(_mm512_slli_epi32(dcdy[i], kFixedOrder)), wide(by0)));
        e[i] = rowStart[i] = reduced(corner);
        sx[i] = _mm512_sub_epi32(_mm512_setzero_si512(), dcdx[i]);
    }
    // Only as many steps as the largest tested bounds hold (1 to 4 pixels in a dense mesh):
    // past a lane's own count its steps are masked off anyway.
    const int steps = _mm512_mask_reduce_max_epi32(tested, pixels);
    const __m512i one = _mm512_set1_epi32(1);
    __m512i column = _mm512_setzero_si512();
    __mmask16 covered = 0;
    for (int k = 0; k < steps; ++k) {
        const __mmask16 valid = _mm512_cmpgt_epi32_mask(pixels, _mm512_set1_epi32(k));
        const __m512i any = _mm512_or_si512(_mm512_or_si512(e[0], e[1]), e[2]);
        covered |= _mm512_mask_cmpge_epi32_mask(valid, any, _mm512_setzero_si512());
        column = _mm512_add_epi32(column, one);
        const __mmask16 wrap = _mm512_cmpeq_epi32_mask(column, w);
        column = _mm512_maskz_mov_epi32(__mmask16(~wrap), column);
        for (int i = 0; i < 3; ++i) {
            rowStart[i] = _mm512_mask_add_epi32(rowStart[i], wrap, rowStart[i], dcdy[i]);
            e[i] = _mm512_mask_blend_epi32(wrap, _mm512_add_epi32(e[i], sx[i]), rowStart[i]);
        }
    }
    return covered & tested;
}

} // namespace

unsigned setupTrianglesAvx512(const glm::vec4 (*window)[3], int count, Cull cull, int width, int height,
                              SetupTriangle out[16], int order[16][3], bool msaa) {
    __m512 fx[3], fy[3], fz[3];
    for (int v = 0; v < 3; ++v) lanes(window, v, fx[v], fy[v], fz[v]);

    // Snap (setup.cpp: snap), NaN failing the range test; lanes past `count` are not kept.
    const __m512 lo = _mm512_set1_ps(kMinCoord), hi = _mm512_set1_ps(kMaxCoord);
    const __m512 half = _mm512_set1_ps(0.5f), fixedOne = _mm512_set1_ps(float(kFixedOne));
    __mmask16 keep = __mmask16((1u << count) - 1u);
    __m512i x[3], y[3];
    for (int v = 0; v < 3; ++v) {
        keep = _mm512_mask_cmp_ps_mask(keep, fx[v], lo, _CMP_GE_OQ) & _mm512_cmp_ps_mask(fx[v], hi, _CMP_LE_OQ);
        keep = _mm512_mask_cmp_ps_mask(keep, fy[v], lo, _CMP_GE_OQ) & _mm512_cmp_ps_mask(fy[v], hi, _CMP_LE_OQ);
        x[v] = _mm512_cvtps_epi32(_mm512_mul_ps(_mm512_sub_ps(fx[v], half), fixedOne));
        y[v] = _mm512_cvtps_epi32(_mm512_mul_ps(_mm512_sub_ps(fy[v], half), fixedOne));
    }

    // Area, facing, culling (fixedArea, culled).
    const Wide area = sub(mul(wide(_mm512_sub_epi32(x[0], x[1])), wide(_mm512_sub_epi32(y[2], y[0]))),
                          mul(wide(_mm512_sub_epi32(x[2], x[0])), wide(_mm512_sub_epi32(y[0], y[1]))));
    const __mmask16 front = compareZero<_CMP_LT_OQ>(area);
    keep &= __mmask16(~compareZero<_CMP_EQ_OQ>(area));
    if (cull == Cull::Back) keep &= front;
    if (cull == Cull::Front) keep &= __mmask16(~front);
    if (!keep) return 0;

    // Extents (of the unswapped vertices: the same set) and the bounding box.
    const __m512i minX = _mm512_min_epi32(x[0], _mm512_min_epi32(x[1], x[2]));
    const __m512i maxX = _mm512_max_epi32(x[0], _mm512_max_epi32(x[1], x[2]));
    const __m512i minY = _mm512_min_epi32(y[0], _mm512_min_epi32(y[1], y[2]));
    const __m512i maxY = _mm512_max_epi32(y[0], _mm512_max_epi32(y[1], y[2]));
    const __m512i zero = _mm512_setzero_si512();
    // With 4× multisampling the bounds grow by the samples' reach (boundingBox's reach).
    const int reach = msaa ? kSampleReach : 0;
    const __m512i up = _mm512_set1_epi32(kFixedOne - 1 - reach), down = _mm512_set1_epi32(reach - 1);
    const __m512i bx0 = _mm512_max_epi32(_mm512_srai_epi32(_mm512_add_epi32(minX, up), kFixedOrder), zero);
    const __m512i by0 = _mm512_max_epi32(_mm512_srai_epi32(_mm512_add_epi32(minY, up), kFixedOrder), zero);
    const __m512i bx1 =
        _mm512_min_epi32(_mm512_srai_epi32(_mm512_add_epi32(maxX, down), kFixedOrder), _mm512_set1_epi32(width - 1));
    const __m512i by1 =
        _mm512_min_epi32(_mm512_srai_epi32(_mm512_add_epi32(maxY, down), kFixedOrder), _mm512_set1_epi32(height - 1));
    keep = _mm512_mask_cmple_epi32_mask(keep, bx0, bx1) & _mm512_cmple_epi32_mask(by0, by1);
    if (!keep) return 0;

    // A front face is drawn as (v1, v0, v2): swap lanes' vertices 0 and 1.
    swapWhere(front, x), swapWhere(front, y), swapWhere(front, fx), swapWhere(front, fy), swapWhere(front, fz);

    // Edge functions (edgeFunction): dcdx, dcdy, and c with the inclusive edges' + 1.
    __m512i dcdx[3], dcdy[3];
    Wide c[3];
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        dcdx[i] = _mm512_sub_epi32(y[i], y[j]);
        dcdy[i] = _mm512_sub_epi32(x[i], x[j]);
        const __mmask16 inclusive = _mm512_cmplt_epi32_mask(dcdx[i], zero) |
                                    _mm512_mask_cmpgt_epi32_mask(_mm512_cmpeq_epi32_mask(dcdx[i], zero), dcdy[i], zero);
        c[i] = addOne(sub(mul(wide(dcdx[i]), wide(x[i])), mul(wide(dcdy[i]), wide(y[i]))), inclusive);
    }

    // Bounds of at most 16 pixels must hold a covered pixel centre; larger ones pass untested.
    // With 4× none is rejected for missing every pixel centre (its samples may still be covered).
    const __m512i one = _mm512_set1_epi32(1);
    const __m512i w = _mm512_add_epi32(_mm512_sub_epi32(bx1, bx0), one);
    const __m512i pixels = _mm512_mullo_epi32(w, _mm512_add_epi32(_mm512_sub_epi32(by1, by0), one));
    const __mmask16 tested = msaa ? 0 : _mm512_mask_cmplt_epi32_mask(keep, pixels, _mm512_set1_epi32(17));
    if (tested) keep &= __mmask16(~tested | coverAPixelCentre(tested, dcdx, dcdy, c, bx0, by0, w, pixels));
    if (!keep) return 0;

    // The z plane (planeSetup, makePlane) from the float vertices in drawing order.
    const auto [a0, dadx, dady] = zPlaneLanes(fx, fy, fz);
    const __m512i smallLimit = _mm512_set1_epi32((msaa ? 15 : 16) * kFixedOne); // setup's kSmall
    const unsigned small = _mm512_cmplt_epi32_mask(_mm512_sub_epi32(maxX, minX), smallLimit) &
                           _mm512_cmplt_epi32_mask(_mm512_sub_epi32(maxY, minY), smallLimit);

    Records records;
    records.build(dcdx, dcdy, c, a0, dadx, dady, bx0, by0, bx1, by1);
    records.write(keep, front, small, out, order);
    return keep;
}

} // namespace phong::soft
