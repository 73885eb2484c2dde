// Triangle setup, AVX2 part: setup.cpp's setupTriangle for 8 triangles at once, one per lane.
// Compiled alone with -mavx2 (no FMA: every float rounds as the scalar code's); primitive
// assembly calls it only where avx2Available().
//
// Consumes: 8 triangles' window-space vertices, the cull mode and the framebuffer size.
// Produces: for each lane setupTriangle would keep, the same SetupTriangle and vertex order,
//           bit for bit (setup_test.cpp compares the two on random and degenerate input):
//   - the snap and range test are the same float operations, lane by lane;
//   - the 64-bit products (area, the edge constants c, E at the bounds' corner) are formed in
//     doubles, where they are exact: operands below 2^23 and 2^31, products below 2^48;
//   - the pixel-centre test of small bounds steps the same reduced 32-bit edge values;
//   - the z plane is planeSetup + makePlane's float operations in the same order.
// A dense mesh spends a fifth of its frame in setup: per triangle mostly branches and 64-bit
// arithmetic, which lanes share here.
#include "soft/setup.hpp"
#include "soft/setup_lanes.hpp"

#if !defined(__AVX2__)
#error "setup_avx2.cpp must be compiled with -mavx2"
#endif

#include <immintrin.h>

namespace phong::soft {

namespace {

// x, y and z of one vertex of the 8 triangles, one triangle per lane: two 4×4 transposes of
// the vec4s as they lie. (Gathering each lane through a stack array stalled: 8 scalar stores
// then one vector load is a failed store forward, 9 per batch.)
void lanes(const glm::vec4 (*window)[3], int vertex, __m256& x, __m256& y, __m256& z) {
    __m128 r[8];
    for (int t = 0; t < 8; ++t) r[t] = _mm_loadu_ps(&window[t][vertex].x);
    _MM_TRANSPOSE4_PS(r[0], r[1], r[2], r[3]);
    _MM_TRANSPOSE4_PS(r[4], r[5], r[6], r[7]);
    x = _mm256_set_m128(r[4], r[0]), y = _mm256_set_m128(r[5], r[1]), z = _mm256_set_m128(r[6], r[2]);
}

__m256i select(__m256i mask, __m256i a, __m256i b) { return _mm256_blendv_epi8(b, a, mask); }
__m256 select(__m256i mask, __m256 a, __m256 b) { return _mm256_blendv_ps(b, a, _mm256_castsi256_ps(mask)); }

// Exact int32 × int32 products and their differences, 4 lanes at a time in doubles.
struct Wide {
    __m256d lo, hi; // lanes 0–3, 4–7
};
Wide wide(__m256i v) {
    return {_mm256_cvtepi32_pd(_mm256_castsi256_si128(v)), _mm256_cvtepi32_pd(_mm256_extracti128_si256(v, 1))};
}
Wide mul(Wide a, Wide b) { return {_mm256_mul_pd(a.lo, b.lo), _mm256_mul_pd(a.hi, b.hi)}; }
Wide sub(Wide a, Wide b) { return {_mm256_sub_pd(a.lo, b.lo), _mm256_sub_pd(a.hi, b.hi)}; }
Wide add(Wide a, Wide b) { return {_mm256_add_pd(a.lo, b.lo), _mm256_add_pd(a.hi, b.hi)}; }
void store(double out[8], Wide w) {
    _mm256_storeu_pd(out, w.lo);
    _mm256_storeu_pd(out + 4, w.hi);
}
// Lanes where the (exact, integral) value compares with 0: _CMP_LT_OQ etc.
template <int Cmp> __m256i compareZero(Wide w) {
    const __m256d zero = _mm256_setzero_pd();
    const __m256 lo = _mm256_castpd_ps(_mm256_cmp_pd(w.lo, zero, Cmp));
    const __m256 hi = _mm256_castpd_ps(_mm256_cmp_pd(w.hi, zero, Cmp));
    // Each 64-bit mask → one 32-bit lane, back in lane order.
    const __m256 packed = _mm256_shuffle_ps(lo, hi, _MM_SHUFFLE(2, 0, 2, 0)); // lo0 lo1 hi0 hi1 | lo2 lo3 hi2 hi3
    return _mm256_permute4x64_epi64(_mm256_castps_si256(packed), _MM_SHUFFLE(3, 1, 2, 0));
}
// (E − 1) >> 8 of exact integral doubles, as int32 (meaningful where it fits, i.e. small bounds).
__m256i reduced(Wide e) {
    const __m256d one = _mm256_set1_pd(1.0), scale = _mm256_set1_pd(1.0 / 256.0);
    const __m128i lo = _mm256_cvttpd_epi32(_mm256_floor_pd(_mm256_mul_pd(_mm256_sub_pd(e.lo, one), scale)));
    const __m128i hi = _mm256_cvttpd_epi32(_mm256_floor_pd(_mm256_mul_pd(_mm256_sub_pd(e.hi, one), scale)));
    return _mm256_set_m128i(hi, lo);
}

} // namespace

unsigned setupTrianglesAvx2(const glm::vec4 (*window)[3], Cull cull, int width, int height, SetupTriangle out[8],
                            int order[8][3], bool msaa) {
    const __m256i allOnes = _mm256_set1_epi32(-1);
    __m256 fx[3], fy[3], fz[3];
    for (int v = 0; v < 3; ++v) lanes(window, v, fx[v], fy[v], fz[v]);

    // Snap (setup.cpp: snap), NaN failing the range test.
    const __m256 lo = _mm256_set1_ps(kMinCoord), hi = _mm256_set1_ps(kMaxCoord);
    const __m256 half = _mm256_set1_ps(0.5f), fixedOne = _mm256_set1_ps(float(kFixedOne));
    __m256 inRange = _mm256_castsi256_ps(allOnes);
    __m256i x[3], y[3];
    for (int v = 0; v < 3; ++v) {
        inRange = _mm256_and_ps(
            inRange, _mm256_and_ps(_mm256_cmp_ps(fx[v], lo, _CMP_GE_OQ), _mm256_cmp_ps(fx[v], hi, _CMP_LE_OQ)));
        inRange = _mm256_and_ps(
            inRange, _mm256_and_ps(_mm256_cmp_ps(fy[v], lo, _CMP_GE_OQ), _mm256_cmp_ps(fy[v], hi, _CMP_LE_OQ)));
        x[v] = _mm256_cvtps_epi32(_mm256_mul_ps(_mm256_sub_ps(fx[v], half), fixedOne));
        y[v] = _mm256_cvtps_epi32(_mm256_mul_ps(_mm256_sub_ps(fy[v], half), fixedOne));
    }
    __m256i keep = _mm256_castps_si256(inRange);

    // Area, facing, culling (fixedArea, culled).
    const Wide area = sub(mul(wide(_mm256_sub_epi32(x[0], x[1])), wide(_mm256_sub_epi32(y[2], y[0]))),
                          mul(wide(_mm256_sub_epi32(x[2], x[0])), wide(_mm256_sub_epi32(y[0], y[1]))));
    const __m256i front = compareZero<_CMP_LT_OQ>(area);
    keep = _mm256_andnot_si256(compareZero<_CMP_EQ_OQ>(area), keep);
    if (cull == Cull::Back) keep = _mm256_and_si256(keep, front);
    if (cull == Cull::Front) keep = _mm256_andnot_si256(front, keep);
    if (_mm256_testz_si256(keep, keep)) return 0;

    // Extents (of the unswapped vertices: the same set) and the bounding box.
    const __m256i minX = _mm256_min_epi32(x[0], _mm256_min_epi32(x[1], x[2]));
    const __m256i maxX = _mm256_max_epi32(x[0], _mm256_max_epi32(x[1], x[2]));
    const __m256i minY = _mm256_min_epi32(y[0], _mm256_min_epi32(y[1], y[2]));
    const __m256i maxY = _mm256_max_epi32(y[0], _mm256_max_epi32(y[1], y[2]));
    const __m256i roundUp = _mm256_set1_epi32(kFixedOne - 1), one = _mm256_set1_epi32(1), zero = _mm256_setzero_si256();
    // With 4× multisampling the bounds grow by the samples' reach (boundingBox's reach).
    const __m256i reach = _mm256_set1_epi32(msaa ? kSampleReach : 0);
    const __m256i up = _mm256_sub_epi32(roundUp, reach), down = _mm256_sub_epi32(reach, one);
    const __m256i bx0 = _mm256_max_epi32(_mm256_srai_epi32(_mm256_add_epi32(minX, up), kFixedOrder), zero);
    const __m256i by0 = _mm256_max_epi32(_mm256_srai_epi32(_mm256_add_epi32(minY, up), kFixedOrder), zero);
    const __m256i bx1 =
        _mm256_min_epi32(_mm256_srai_epi32(_mm256_add_epi32(maxX, down), kFixedOrder), _mm256_set1_epi32(width - 1));
    const __m256i by1 =
        _mm256_min_epi32(_mm256_srai_epi32(_mm256_add_epi32(maxY, down), kFixedOrder), _mm256_set1_epi32(height - 1));
    keep = _mm256_andnot_si256(_mm256_or_si256(_mm256_cmpgt_epi32(bx0, bx1), _mm256_cmpgt_epi32(by0, by1)), keep);
    if (_mm256_testz_si256(keep, keep)) return 0;

    // A front face is drawn as (v1, v0, v2): swap lanes' vertices 0 and 1.
    const __m256i sx0 = select(front, x[1], x[0]), sx1 = select(front, x[0], x[1]);
    const __m256i sy0 = select(front, y[1], y[0]), sy1 = select(front, y[0], y[1]);
    x[0] = sx0, x[1] = sx1, y[0] = sy0, y[1] = sy1;
    const __m256 wx0 = select(front, fx[1], fx[0]), wx1 = select(front, fx[0], fx[1]);
    const __m256 wy0 = select(front, fy[1], fy[0]), wy1 = select(front, fy[0], fy[1]);
    const __m256 wz0 = select(front, fz[1], fz[0]), wz1 = select(front, fz[0], fz[1]);
    fx[0] = wx0, fx[1] = wx1, fy[0] = wy0, fy[1] = wy1, fz[0] = wz0, fz[1] = wz1;

    // Edge functions (edgeFunction): dcdx, dcdy, and c with the inclusive edges' + 1.
    __m256i dcdx[3], dcdy[3];
    Wide c[3];
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        dcdx[i] = _mm256_sub_epi32(y[i], y[j]);
        dcdy[i] = _mm256_sub_epi32(x[i], x[j]);
        const __m256i inclusive =
            _mm256_or_si256(_mm256_cmpgt_epi32(zero, dcdx[i]),
                            _mm256_and_si256(_mm256_cmpeq_epi32(dcdx[i], zero), _mm256_cmpgt_epi32(dcdy[i], zero)));
        c[i] = add(sub(mul(wide(dcdx[i]), wide(x[i])), mul(wide(dcdy[i]), wide(y[i]))),
                   wide(_mm256_and_si256(inclusive, one)));
    }

    // The pixel-centre test of bounds of at most 16 pixels (coversAPixelCentre), every lane
    // stepping its own w × h pixels in row order; larger bounds pass untested.
    const __m256i w = _mm256_add_epi32(_mm256_sub_epi32(bx1, bx0), one),
                  h = _mm256_add_epi32(_mm256_sub_epi32(by1, by0), one);
    const __m256i pixels = _mm256_mullo_epi32(w, h);
    // With 4× none is rejected for missing every pixel centre (its samples may still be covered).
    const __m256i tested = msaa ? zero : _mm256_and_si256(keep, _mm256_cmpgt_epi32(_mm256_set1_epi32(17), pixels));
    if (!_mm256_testz_si256(tested, tested)) {
        __m256i e[3], rowStart[3], sx[3], sy[3];
        for (int i = 0; i < 3; ++i) {
            const Wide corner = add(sub(c[i], mul(wide(_mm256_slli_epi32(dcdx[i], kFixedOrder)), wide(bx0))),
                                    mul(wide(_mm256_slli_epi32(dcdy[i], kFixedOrder)), wide(by0)));
            e[i] = rowStart[i] = reduced(corner);
            sx[i] = _mm256_sub_epi32(zero, dcdx[i]), sy[i] = dcdy[i];
        }
        // Only as many steps as the largest tested bounds hold (1 to 4 pixels in a dense mesh):
        // past a lane's own count its steps are masked off anyway.
        const __m256i counts = _mm256_and_si256(tested, pixels);
        __m128i most = _mm_max_epi32(_mm256_castsi256_si128(counts), _mm256_extracti128_si256(counts, 1));
        most = _mm_max_epi32(most, _mm_shuffle_epi32(most, _MM_SHUFFLE(1, 0, 3, 2)));
        most = _mm_max_epi32(most, _mm_shuffle_epi32(most, _MM_SHUFFLE(2, 3, 0, 1)));
        const int steps = _mm_cvtsi128_si32(most);
        __m256i covered = zero, column = zero;
        for (int k = 0; k < steps; ++k) {
            const __m256i valid = _mm256_cmpgt_epi32(pixels, _mm256_set1_epi32(k));
            const __m256i inside = _mm256_cmpgt_epi32(_mm256_or_si256(_mm256_or_si256(e[0], e[1]), e[2]), allOnes);
            covered = _mm256_or_si256(covered, _mm256_and_si256(valid, inside));
            column = _mm256_add_epi32(column, one);
            const __m256i wrap = _mm256_cmpeq_epi32(column, w);
            column = _mm256_andnot_si256(wrap, column);
            for (int i = 0; i < 3; ++i) {
                rowStart[i] = select(wrap, _mm256_add_epi32(rowStart[i], sy[i]), rowStart[i]);
                e[i] = select(wrap, rowStart[i], _mm256_add_epi32(e[i], sx[i]));
            }
        }
        keep = _mm256_andnot_si256(_mm256_andnot_si256(covered, tested), keep);
    }
    const unsigned kept = unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(keep)));
    if (!kept) return 0;

    // The z plane (planeSetup, makePlane) from the float vertices in drawing order.
    const auto [a0, dadx, dady] = zPlaneLanes(fx, fy, fz);
    const __m256i smallLimit = _mm256_set1_epi32((msaa ? 15 : 16) * kFixedOne); // setup's kSmall
    const __m256i small = _mm256_and_si256(_mm256_cmpgt_epi32(smallLimit, _mm256_sub_epi32(maxX, minX)),
                                           _mm256_cmpgt_epi32(smallLimit, _mm256_sub_epi32(maxY, minY)));

    alignas(32) std::int32_t ex[3][8], ey[3][8], bounds[4][8], smallLanes[8], frontLanes[8];
    alignas(32) float za0[8], zdx[8], zdy[8];
    double cs[3][8];
    for (int i = 0; i < 3; ++i) {
        _mm256_store_si256(reinterpret_cast<__m256i*>(ex[i]), _mm256_slli_epi32(dcdx[i], kFixedOrder));
        _mm256_store_si256(reinterpret_cast<__m256i*>(ey[i]), _mm256_slli_epi32(dcdy[i], kFixedOrder));
        store(cs[i], c[i]);
    }
    _mm256_store_si256(reinterpret_cast<__m256i*>(bounds[0]), bx0);
    _mm256_store_si256(reinterpret_cast<__m256i*>(bounds[1]), by0);
    _mm256_store_si256(reinterpret_cast<__m256i*>(bounds[2]), bx1);
    _mm256_store_si256(reinterpret_cast<__m256i*>(bounds[3]), by1);
    _mm256_store_si256(reinterpret_cast<__m256i*>(smallLanes), small);
    _mm256_store_si256(reinterpret_cast<__m256i*>(frontLanes), front);
    _mm256_store_ps(za0, a0), _mm256_store_ps(zdx, dadx), _mm256_store_ps(zdy, dady);
    SetupTriangle* s = out;
    for (unsigned bits = kept; bits; bits &= bits - 1, ++s) {
        const int t = __builtin_ctz(bits);
        for (int i = 0; i < 3; ++i) s->edge[i] = {std::int64_t(cs[i][t]), ex[i][t], ey[i][t]};
        s->z = {za0[t], zdx[t], zdy[t]};
        s->minX = std::int16_t(bounds[0][t]), s->minY = std::int16_t(bounds[1][t]);
        s->maxX = std::int16_t(bounds[2][t]), s->maxY = std::int16_t(bounds[3][t]);
        s->front = frontLanes[t] ? 1 : 0;
        s->small = smallLanes[t] ? 1 : 0;
        order[t][0] = frontLanes[t] ? 1 : 0, order[t][1] = frontLanes[t] ? 0 : 1, order[t][2] = 2;
    }
    return kept;
}

} // namespace phong::soft
