// Shadow sampler (issue 17): phong.frag's shadowFactor() — texture(sampler2DShadow, p) with
// LINEAR filtering, CLAMP_TO_EDGE and COMPARE_REF_TO_TEXTURE / LEQUAL — as llvmpipe's SoA
// sampler computes it (lp_bld_sample_soa.c):
//
//   - coordinates: u = min(s·N, N) − 0.5, then max(u, 0); x0 = ⌊u⌋, weight u − x0,
//     x1 = min(x0 + 1, N − 1) (lp_build_sample_wrap_linear, CLAMP_TO_EDGE); the same in t;
//   - the reference: clamped to [0, 1] (NaN → 0) in float, not quantized to 24 bits;
//   - each texel: unorm24 → float as d · float(1/(2^24 − 1)) (lp_build_unsigned_norm_to_float),
//     compared first (ref ≤ texel, ordered), then the 0/1 results weighted in float:
//     lp_build_masklerp across (ws·m01 + (1 − ws)·m00), then lp_build_lerp down, a fused
//     multiply-add (llvm.fmuladd) where the host has FMA.
//
// Consumes: a light's shadow map (shadow_map.hpp) and a world position.
// Produces: the fraction of the light that reaches it, in [0, 1].
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace phong::soft {

struct ShadowMap {
    int size = 0;
    std::vector<std::uint32_t> depth; // 24-bit unorm; row 0 is t = 0 (window y = 0 of the depth pass)
    glm::mat4 shadowMat{1.0f};        // shadow_frustum.hpp's world → (s, t, depth) · w
};

// The map's filtered comparison at (s, t) against `ref`.
float shadowCompare(const ShadowMap& map, float s, float t, float ref);

// phong.frag's shadowFactor(): shadowMat · (worldPos, 1) as Mesa lowers mat4 · vec4 (a left
// fold, unfused), divided by w, then shadowCompare.
float shadowFactorAt(const ShadowMap& map, glm::vec3 worldPos);

} // namespace phong::soft
