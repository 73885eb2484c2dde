// Fragment stage, AVX2 + FMA part: the fragment shader (fragment_shader.hpp) two quads at a
// time, in 8-wide vectors. This file alone is compiled with -mavx2 -mfma -ffp-contract=fast
// (CMakeLists.txt); fragment_stage.cpp calls it only on CPUs that have both, so the binary
// still runs on any x86-64. simd.hpp's inline namespace keeps its functions apart from the
// SSE2 ones of the same name.
//
// Consumes: two quads of one object, each with its triangle's Interpolants.
// Produces: their QuadColours — a·b + c fused, so they may differ from the SSE2 build in the
//           last bit of a float (never across thread counts).
#include "soft/fragment_shader.hpp"

#if !defined(PHONG_SIMD_AVX2)
#error "fragment_stage_avx2.cpp must be compiled with -mavx2 -mfma"
#endif

namespace phong::soft {

void shadeQuadPairAvx2(const FrameShading& frame, const FragmentStage::Interpolants* const in[2], const int x[2],
                       const int y[2], QuadColour out[2]) {
    fragment::QuadBatch<simd::F8> batch{
        {in[0], in[1]}, _mm_setr_epi32(x[0], x[1], x[0], x[0]), _mm_setr_epi32(y[0], y[1], y[0], y[0])};
    fragment::shadeQuads(frame, batch, out);
}

} // namespace phong::soft
