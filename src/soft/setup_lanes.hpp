// Triangle setup's z plane for a vector of triangles, one per lane: what setup_avx2.cpp and
// setup_avx512.cpp share.
//
// Consumes: the three vertices' window x, y and z_w in drawing order, as GCC vector types of
//           floats (__m256, __m512: their +, −, ×, ÷ are the lane-wise IEEE operations).
// Produces: the z plane's a0, dadx and dady: planeSetup + makePlane's operations (setup.hpp) in
//           the same order, so the same bits in every lane where the including file is built
//           without FMA contraction (both are).
#pragma once

namespace phong::soft {

template <class V> struct ZPlaneLanes { V a0, dadx, dady; };

template <class V> ZPlaneLanes<V> zPlaneLanes(const V fx[3], const V fy[3], const V fz[3]) {
    const V px0 = fx[0] - 0.5f, py0 = fy[0] - 0.5f;
    const V dx01 = fx[0] - fx[1], dy01 = fy[0] - fy[1];
    const V dx20 = fx[2] - fx[0], dy20 = fy[2] - fy[0];
    const V oneOverArea = 1.0f / (dx01 * dy20 - dx20 * dy01);
    const V da01 = fz[0] - fz[1], da20 = fz[2] - fz[0];
    const V dadx = (da01 * dy20 - dy01 * da20) * oneOverArea;
    const V dady = (da20 * dx01 - dx20 * da01) * oneOverArea;
    return {fz[0] - (dadx * px0 + dady * py0), dadx, dady};
}

} // namespace phong::soft
