// Sampler, AVX-512 part for packed lanes (fragment_stage_avx512.cpp: the covered pixels of
// several quads in one vector): each quad's mip level and weight from its 4 pixels, then 16
// lanes filtered each at its own quad's level and weight. Compiled with the AVX-512 flags and
// no FMA contraction, as sampler_avx512.cpp (CMakeLists.txt).
//
// Consumes: Texture levels; 4 quads' (s, t), or 16 lanes' (s, t, level, weight).
// Produces: the levels and weights; each lane's texels exactly as its quad's in
//           sampleQuadsAvx512 (sampler_test.cpp: PackedLanesMatchTheirQuadsTexelsBitForBit).
#include "soft/sampler_avx512_filter.hpp"

namespace phong::soft::detail {

using namespace filter16;

bool packedLanesServe(const Texture& texture) { return vectorFilter(texture) && texture.levels.size() <= 16; }

void quadMipAvx512(const Texture& texture, const float* s, const float* t, std::int32_t level0[16],
                   std::int32_t weight[16]) {
    const MipLanes mip = quadMipLanes(texture, _mm512_loadu_ps(s), _mm512_loadu_ps(t));
    _mm512_storeu_si512(level0, mip.level0);
    _mm512_storeu_si512(weight, mip.weight);
}

namespace {

// The texels of 16 lanes that each bring their quad's level and weight (quadMipAvx512).
__m512i laneTexels(const Texture& texture, const float* s, const float* t, const std::int32_t* level0,
                   const std::int32_t* weight) {
    const __m512 s16 = _mm512_loadu_ps(s), t16 = _mm512_loadu_ps(t);
    const MipLanes mip{_mm512_loadu_si512(level0), _mm512_loadu_si512(weight)};
    if (texture.filter != Filter::Trilinear)
        return filterLevels<true>(texture, oneLevel(texture.levels[0]), oneLevel(texture.levels[0]),
                                  _mm512_setzero_si512(), s16, t16);
    __m512i rgba;
    trilinearTexels<true>(texture, mip, s16, t16, rgba); // packedLanesServe: ≤ 16 levels, never false
    return rgba;
}

} // namespace

void sampleLanesAvx512(const Texture& texture, const float* s, const float* t, const std::int32_t* level0,
                       const std::int32_t* weight, QuadsRgb& out) {
    const __m512i rgba = laneTexels(texture, s, t, level0, weight);
    _mm512_storeu_ps(out.r, channel(rgba, 0));
    _mm512_storeu_ps(out.g, channel(rgba, 8));
    _mm512_storeu_ps(out.b, channel(rgba, 16));
}

void sampleLaneRowsRgba8Avx512(const Texture& texture, const float* s, const float* t, const std::int32_t* level0,
                               const std::int32_t* weight, int rows, std::uint32_t* out) {
    for (int k = 0; k < rows; ++k)
        storeRgba8(laneTexels(texture, s + 16 * k, t + 16 * k, level0 + 16 * k, weight + 16 * k), out + 16 * k);
}

} // namespace phong::soft::detail
