// The shadow sampler, scalar and exact to llvmpipe's float operations (see shadow_sampler.hpp).
#include "soft/shadow_sampler.hpp"

#include <algorithm>
#include <cmath>

namespace phong::soft {

namespace {

bool hostHasFma() {
    static const bool has = __builtin_cpu_supports("fma");
    return has;
}

struct Axis {
    int i0, i1;
    float weight;
};

// lp_build_sample_wrap_linear, CLAMP_TO_EDGE, normalized coordinates.
Axis wrapLinear(float coord, int size) {
    const float length = float(size);
    float u = coord * length;
    u = u < length ? u : length; // lp_build_min_ext: a NaN coordinate takes the length
    u = u - 0.5f;
    u = std::max(u, 0.0f);
    const int i0 = int(u); // u ≥ 0: the floor
    return {i0, std::min(i0 + 1, size - 1), u - float(i0)};
}

} // namespace

float shadowCompare(const ShadowMap& map, float s, float t, float ref) {
    ref = ref > 0.0f ? std::min(ref, 1.0f) : 0.0f; // lp_build_clamp_zero_one_nanzero
    const Axis x = wrapLinear(s, map.size), y = wrapLinear(t, map.size);
    const float toFloat = float(1.0 / 16777215.0);
    auto lit = [&](int xi, int yi) {
        const float texel = float(map.depth[std::size_t(yi) * std::size_t(map.size) + std::size_t(xi)]) * toFloat;
        return ref <= texel;
    };
    // lp_build_masklerp: (weight & mask1) + ((1 − weight) & mask0)
    auto across = [&](int yi) { return (lit(x.i1, yi) ? x.weight : 0.0f) + (lit(x.i0, yi) ? 1.0f - x.weight : 0.0f); };
    const float v0 = across(y.i0), v1 = across(y.i1);
    return hostHasFma() ? std::fma(y.weight, v1 - v0, v0) : y.weight * (v1 - v0) + v0;
}

float shadowFactorAt(const ShadowMap& map, glm::vec3 p) {
    const glm::mat4& m = map.shadowMat;
    glm::vec4 c = m[0] * p.x;
    c = c + m[1] * p.y;
    c = c + m[2] * p.z;
    c = c + m[3];
    return shadowCompare(map, c.x / c.w, c.y / c.w, c.z / c.w);
}

} // namespace phong::soft
