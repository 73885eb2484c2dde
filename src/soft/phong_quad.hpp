// The Phong model of src/shading/phong.hpp, four pixels wide: the same functions, names and
// order of float operations, so that each lane rounds as the scalar code does (pow aside,
// simd.hpp: powPositive). Keep it side by side with phong.hpp when changing either.
#pragma once

#include "soft/fragment_stage.hpp"
#include "soft/simd.hpp"

#include "shading/phong.hpp"

namespace phong::soft::quad {

using namespace simd;

struct SurfaceColours {
    V3 md;
    glm::vec3 ms, ma, me;
    float sh;
};

struct Terms {
    V3 diffuse{}, specular{};
    glm::vec3 ambient{0.0f};
    glm::vec3 emissive{0.0f};
    V3 colour() const { return diffuse + specular + splat(ambient) + splat(emissive); }
};

// r = 2n(n·l) − l
inline V3 reflectToLight(V3 n, V3 l) { return (splat(2.0f) * n) * dot(n, l) - l; }

inline F4 smoothstep(float edge0, float edge1, F4 x) {
    F4 t = clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

struct Incidence {
    V3 l;
    F4 attenuation;
};

inline Incidence incidence(const ShadingLight& s, V3 worldPos) {
    const Light& light = s.light;
    if (light.type == LightType::Directional) return {splat(s.l), splat(1.0f)};
    V3 toLight = splat(light.position) - worldPos;
    F4 d = length(toLight);
    Incidence in{toLight / d, 1.0f / (light.attenuation.x + light.attenuation.y * d + light.attenuation.z * d * d)};
    if (light.type == LightType::Spot)
        in.attenuation = in.attenuation * smoothstep(light.cosOuter, light.cosInner, dot(-in.l, splat(s.spotDir)));
    return in;
}

inline F4 specularFactor(V3 n, V3 l, V3 v, float sh) {
    V3 r = reflectToLight(n, l);
    return powPositive(max(dot(r, v), splat(0.0f)), sh);
}

inline Terms phongTerms(V3 n, V3 v, V3 worldPos, const SurfaceColours& m, std::span<const ShadingLight> lights) {
    Terms sum;
    sum.diffuse = splat(glm::vec3(0.0f));
    sum.specular = splat(glm::vec3(0.0f));
    for (const ShadingLight& s : lights) {
        Incidence in = incidence(s, worldPos);
        sum.diffuse += in.attenuation * max(dot(n, in.l), splat(0.0f)) * splat(s.light.diffuse) * m.md;
        sum.specular += in.attenuation * specularFactor(n, in.l, v, m.sh) * splat(s.light.specular) * splat(m.ms);
        sum.ambient += s.light.ambient * m.ma;
    }
    sum.emissive = m.me;
    return sum;
}

} // namespace phong::soft::quad
