// Triangle setup: fixed-point snap, area and culling, bounding box, edge functions with the
// fill rule (lp_setup_tri.c: calc_fixed_position, triangle_both, do_triangle_ccw).
#include "soft/setup.hpp"

#include <algorithm>
#include <emmintrin.h>

namespace phong::soft {

namespace {

struct FixedTriangle {
    std::int32_t x[3], y[3];
    std::int32_t minX, maxX, minY, maxY; // the snapped vertices' extent
};

// The snapped vertices as vectors: lanes 0–2 are v0, v1, v2; lane 3 repeats v2.
struct SnappedVertices {
    __m128i x, y;
};

// The 4 lanes' 32-bit integers as scalars (SSE2 has no pextrd).
void extract3(__m128i v, std::int32_t out[3]) {
    out[0] = _mm_cvtsi128_si32(v);
    out[1] = _mm_cvtsi128_si32(_mm_shuffle_epi32(v, _MM_SHUFFLE(1, 1, 1, 1)));
    out[2] = _mm_cvtsi128_si32(_mm_shuffle_epi32(v, _MM_SHUFFLE(2, 2, 2, 2)));
}

// lp_setup_tri.c: calc_fixed_position — (v − pixel_offset)·FIXED_ONE rounded to nearest
// even (cvtps2dq), so pixel centres land on integers. All three vertices at once: written
// one float at a time, the compiler stored the six results separately and reloaded pairs of
// them as one 64-bit value, a store-forwarding stall that took most of setup's time.
bool snap(const glm::vec4 window[3], SnappedVertices& f) {
    const __m128 x = _mm_setr_ps(window[0].x, window[1].x, window[2].x, window[2].x);
    const __m128 y = _mm_setr_ps(window[0].y, window[1].y, window[2].y, window[2].y);
    const __m128 lo = _mm_set1_ps(kMinCoord), hi = _mm_set1_ps(kMaxCoord);
    const __m128 inRange = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(x, lo), _mm_cmple_ps(x, hi)),
                                      _mm_and_ps(_mm_cmpge_ps(y, lo), _mm_cmple_ps(y, hi))); // false for NaN
    if (_mm_movemask_ps(inRange) != 0xF) return false;
    const __m128 half = _mm_set1_ps(0.5f), one = _mm_set1_ps(float(kFixedOne));
    f.x = _mm_cvtps_epi32(_mm_mul_ps(_mm_sub_ps(x, half), one));
    f.y = _mm_cvtps_epi32(_mm_mul_ps(_mm_sub_ps(y, half), one));
    return true;
}

// The smallest and largest of lanes 0–2 (lane 3 repeats lane 2), through floats: snapped
// coordinates stay below 2^23 in magnitude, so both conversions are exact, and SSE2 has no
// 32-bit integer min or max. Branch-free, unlike std::min of three, which a mesh's random
// orientations made a steady source of mispredicted branches.
void extent(__m128i v, std::int32_t& lo, std::int32_t& hi) {
    const __m128 f = _mm_cvtepi32_ps(v);
    __m128 mn = _mm_min_ps(f, _mm_shuffle_ps(f, f, _MM_SHUFFLE(2, 3, 0, 1)));
    __m128 mx = _mm_max_ps(f, _mm_shuffle_ps(f, f, _MM_SHUFFLE(2, 3, 0, 1)));
    mn = _mm_min_ps(mn, _mm_shuffle_ps(mn, mn, _MM_SHUFFLE(1, 0, 3, 2)));
    mx = _mm_max_ps(mx, _mm_shuffle_ps(mx, mx, _MM_SHUFFLE(1, 0, 3, 2)));
    lo = _mm_cvtss_si32(mn), hi = _mm_cvtss_si32(mx);
}

// lp_setup_tri.c: rotate_fixed_position_01 — a front face is drawn as (v1, v0, v2). Lanes are
// swapped by a select, not a branch: front and back faces alternate unpredictably in a mesh.
FixedTriangle fixedTriangle(const SnappedVertices& v, bool front) {
    const __m128i swap = _mm_set1_epi32(-std::int32_t(front));
    const __m128i x =
        _mm_or_si128(_mm_and_si128(swap, _mm_shuffle_epi32(v.x, _MM_SHUFFLE(3, 2, 0, 1))), _mm_andnot_si128(swap, v.x));
    const __m128i y =
        _mm_or_si128(_mm_and_si128(swap, _mm_shuffle_epi32(v.y, _MM_SHUFFLE(3, 2, 0, 1))), _mm_andnot_si128(swap, v.y));
    FixedTriangle f;
    extract3(x, f.x);
    extract3(y, f.y);
    extent(v.x, f.minX, f.maxX);
    extent(v.y, f.minY, f.maxY);
    return f;
}

// llvmpipe's area: dx01·dy20 − dx20·dy01, negative for counter-clockwise in GL window
// coordinates (y up).
std::int64_t fixedArea(const SnappedVertices& v) {
    std::int32_t x[3], y[3];
    extract3(v.x, x);
    extract3(v.y, y);
    std::int64_t dx01 = x[0] - x[1], dy01 = y[0] - y[1];
    std::int64_t dx20 = x[2] - x[0], dy20 = y[2] - y[0];
    return dx01 * dy20 - dx20 * dy01;
}

bool culled(Cull cull, bool front) { return (cull == Cull::Back && !front) || (cull == Cull::Front && front); }

// do_triangle_ccw's bounding box: x0 = min >> 8 inclusive, x1 = (max − 1) >> 8 inclusive,
// the same in y (bottom_edge_rule = 0), then trimmed to the framebuffer.
//
// Pixel centres are the multiples of kFixedOne, and a pixel whose centre lies left of (below)
// every vertex can never be covered: x0 rounds the minimum *up* to the first centre at or
// right of it. That drops only pixels the edge functions reject anyway, so the image is the
// same — but the many tiny triangles of a dense mesh that enclose no pixel centre at all end
// here, before their edge functions and depth plane are built, binned and rasterized.
// With 4× multisampling (`reach`, 1/256 px: how far the samples lie from the pixel centre)
// the bounds grow by that much on every side (setupTriangleMsaa).
bool boundingBox(const FixedTriangle& f, int width, int height, SetupTriangle& t, int reach = 0) {
    constexpr int kRoundUp = kFixedOne - 1;
    int x0 = (f.minX - reach + kRoundUp) >> kFixedOrder;
    int x1 = (f.maxX + reach - 1) >> kFixedOrder;
    int y0 = (f.minY - reach + kRoundUp) >> kFixedOrder;
    int y1 = (f.maxY + reach - 1) >> kFixedOrder;
    x0 = std::max(x0, 0), y0 = std::max(y0, 0);
    x1 = std::min(x1, width - 1), y1 = std::min(y1, height - 1);
    if (x0 > x1 || y0 > y1) return false;
    t.minX = std::int16_t(x0), t.maxX = std::int16_t(x1), t.minY = std::int16_t(y0), t.maxY = std::int16_t(y1);
    return true;
}

// do_triangle_ccw's half-edge constants. llvmpipe treats row 0 as its top; in GL window
// coordinates (y up) its top-left rule therefore includes left and *bottom* edges.
EdgeFunction edgeFunction(const FixedTriangle& f, int i) {
    int j = (i + 1) % 3;
    std::int32_t dcdx = f.y[i] - f.y[j];
    std::int32_t dcdy = f.x[i] - f.x[j];
    EdgeFunction e;
    e.c = std::int64_t(dcdx) * f.x[i] - std::int64_t(dcdy) * f.y[i];
    e.c += std::int64_t((dcdx < 0) | ((dcdx == 0) & (dcdy > 0))); // the inclusive edges, without a branch
    e.dcdx = dcdx * kFixedOne;
    e.dcdy = dcdy * kFixedOne;
    return e;
}

// A triangle whose bounds hold a handful of pixels (most of a dense mesh's) is tested at
// those centres right here, by the rasterizer's own rule (inside when every E > 0): one that
// covers none ends before its depth plane is built, binned and rasterized. Larger ones, which
// almost always cover something, go on untested.
bool coversAPixelCentre(const SetupTriangle& t) {
    const int w = t.maxX - t.minX + 1, h = t.maxY - t.minY + 1;
    if (w * h > 16) return true;
    // The rasterizer's reduced 32-bit edge values ((E − 1) >> 8, ≥ 0 where E > 0), exact this
    // close to the triangle, 4 pixels of a row at a time and without a branch per pixel: front
    // and back faces, covered and empty, alternate too unpredictably for one (stepping 64-bit
    // values with an early exit made this test a leading cost of setup).
    const __m128i lane = _mm_setr_epi32(0, 1, 2, 3);
    __m128i row[3], stepX[3], stepY[3];
    for (int i = 0; i < 3; ++i) {
        const EdgeFunction& f = t.edge[i];
        const std::int64_t e = f.c - std::int64_t(f.dcdx) * t.minX + std::int64_t(f.dcdy) * t.minY;
        const std::int32_t sx = -(f.dcdx >> kFixedOrder), sy = f.dcdy >> kFixedOrder;
        row[i] = _mm_add_epi32(_mm_set1_epi32(reducedEdge(e)), _mm_setr_epi32(0, sx, 2 * sx, 3 * sx));
        stepX[i] = _mm_set1_epi32(4 * sx);
        stepY[i] = _mm_set1_epi32(sy);
    }
    __m128i covered = _mm_setzero_si128();
    for (int y = 0; y < h; ++y) {
        __m128i e0 = row[0], e1 = row[1], e2 = row[2];
        for (int x = 0; x < w; x += 4) {
            const __m128i outside = _mm_srai_epi32(_mm_or_si128(_mm_or_si128(e0, e1), e2), 31);
            const __m128i inBounds = _mm_cmpgt_epi32(_mm_set1_epi32(w - x), lane);
            covered = _mm_or_si128(covered, _mm_andnot_si128(outside, inBounds));
            e0 = _mm_add_epi32(e0, stepX[0]), e1 = _mm_add_epi32(e1, stepX[1]), e2 = _mm_add_epi32(e2, stepX[2]);
        }
        for (int i = 0; i < 3; ++i) row[i] = _mm_add_epi32(row[i], stepY[i]);
    }
    return _mm_movemask_epi8(covered) != 0;
}

// setupTriangle (Msaa false) and setupTriangleMsaa (true): only the bounds, the pixel-centre
// rejection and the small-triangle limit differ.
template <bool Msaa>
inline bool setup(const glm::vec4 window[3], Cull cull, int width, int height, SetupTriangle& out, int order[3]) {
    SnappedVertices snapped;
    if (!snap(window, snapped)) return false;
    std::int64_t area = fixedArea(snapped);
    if (area == 0) return false;
    bool front = area < 0;
    if (culled(cull, front)) return false;
    const FixedTriangle f = fixedTriangle(snapped, front);
    order[0] = int(front), order[1] = 1 - int(front), order[2] = 2;
    if (!boundingBox(f, width, height, out, Msaa ? kSampleReach : 0)) return false;
    for (int i = 0; i < 3; ++i) out.edge[i] = edgeFunction(f, i);
    if (!Msaa && !coversAPixelCentre(out)) return false;
    PlaneSetup s = planeSetup(window[order[0]], window[order[1]], window[order[2]]);
    out.z = makePlane(s, window[order[0]].z, window[order[1]].z, window[order[2]].z);
    out.front = front ? 1 : 0;
    // With 4×, bounds up to 15 px + 2 × 0.375 wide stay within the 16 px the small paths handle.
    constexpr int kSmall = (Msaa ? 15 : 16) * kFixedOne;
    out.small = f.maxX - f.minX < kSmall && f.maxY - f.minY < kSmall;
    return true;
}

} // namespace

bool setupTriangle(const glm::vec4 window[3], Cull cull, int width, int height, SetupTriangle& out, int order[3]) {
    return setup<false>(window, cull, width, height, out, order);
}

bool setupTriangleMsaa(const glm::vec4 window[3], Cull cull, int width, int height, SetupTriangle& out, int order[3]) {
    return setup<true>(window, cull, width, height, out, order);
}

} // namespace phong::soft
