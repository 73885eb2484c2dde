// The Phong model of src/shading/phong.hpp, one lane per pixel of one quad (F4) or two (F8):
// the same functions, names and order of float operations, so that each lane rounds as the
// scalar code does (pow aside, simd.hpp: powPositive). Keep it side by side with phong.hpp
// when changing either.
#pragma once

#include "soft/fragment_stage.hpp"
#include "soft/simd.hpp"

#include "shading/phong.hpp"

namespace phong::soft::quad {

inline namespace PHONG_SIMD_ISA {

using namespace simd;

// md, ms and me vary per pixel (their maps); ma is the material's constant.
template <class F> struct SurfaceColours {
    Vec3<F> md, ms;
    glm::vec3 ma;
    Vec3<F> me;
    float sh;
    bool blinn = false;
};

template <class F> struct Terms {
    Vec3<F> diffuse, specular; // phongTerms sets every member: no zeroing of 3 vectors per call
    glm::vec3 ambient{0.0f};
    Vec3<F> emissive;
    Vec3<F> colour() const { return diffuse + specular + lanes3<F>(ambient) + emissive; }
};

// r = 2n(n·l) − l, as n · (2(n·l)) − l: doubling is exact, so (2n)·d and n·(2d) are the same
// product and every lane rounds as phong.hpp's (2n)·d − l does, fused or not; one multiply
// instead of three.
template <class F> inline Vec3<F> reflectToLight(Vec3<F> n, Vec3<F> l) { return n * (lanes<F>(2.0f) * dot(n, l)) - l; }

template <class F> inline F smoothstep(float edge0, float edge1, F x) {
    F t = clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

template <class F> struct Incidence {
    Vec3<F> l;
    F attenuation;
};

template <class F> inline Incidence<F> incidence(const ShadingLight& s, Vec3<F> worldPos) {
    const Light& light = s.light;
    if (light.type == LightType::Directional) return {lanes3<F>(s.l), lanes<F>(1.0f)};
    Vec3<F> toLight = lanes3<F>(light.position) - worldPos;
    F d = length(toLight);
    Incidence<F> in{toLight / d, 1.0f / (light.attenuation.x + light.attenuation.y * d + light.attenuation.z * d * d)};
    if (light.type == LightType::Spot)
        in.attenuation = in.attenuation * smoothstep(light.cosOuter, light.cosInner, dot(-in.l, lanes3<F>(s.spotDir)));
    return in;
}

// max(r·v, 0)^sh
template <class F> inline F specularFactor(Vec3<F> n, Vec3<F> l, Vec3<F> v, float sh) {
    Vec3<F> r = reflectToLight(n, l);
    return powPositive(max(dot(r, v), lanes<F>(0.0f)), sh);
}

// max(n·h, 0)^sh, h = normalize(l + v)
template <class F> inline F blinnFactor(Vec3<F> n, Vec3<F> l, Vec3<F> v, float sh) {
    Vec3<F> h = normalize(l + v);
    return powPositive(max(dot(n, h), lanes<F>(0.0f)), sh);
}

// shadowFactorAt (shadow_sampler.hpp) lane by lane: compiled once, outside the FMA build.
template <class F> inline F shadowFactor(const ShadowMap& map, Vec3<F> p) {
    constexpr int kLanes = 4 * kQuads<F>;
    float x[kLanes], y[kLanes], z[kLanes], out[kLanes];
    store(x, p.x), store(y, p.y), store(z, p.z);
    for (int i = 0; i < kLanes; ++i) out[i] = shadowFactorAt(map, {x[i], y[i], z[i]});
    return load(out, F{});
}

// One light's factors that its colours and then md and ms multiply: attenuation · max(n·l, 0)
// and attenuation · spec. They need neither map, so the fragment shader starts this long chain
// of dependent operations (normalize, pow) before it samples the maps, and the core runs the
// sampler's work in its latency. One vector each, not the light's colours times them (three
// each): the factors wait in memory while the maps are sampled, and stores are what this
// machine's cores have least of. (f · c) · md is the product phong.hpp rounds either way.
template <class F> struct LightFactors {
    F diffuse, specular;
};

template <class F>
PHONG_ALWAYS_INLINE LightFactors<F> lightFactors(const ShadingLight& s, Vec3<F> n, Vec3<F> v, Vec3<F> worldPos, float sh,
                                    bool blinn) {
    Incidence<F> in = incidence(s, worldPos);
    F spec = blinn ? blinnFactor(n, in.l, v, sh) : specularFactor(n, in.l, v, sh);
    return {in.attenuation * max(dot(n, in.l), lanes<F>(0.0f)), in.attenuation * spec};
}

// sum += the light's terms, in phong.hpp's order: diffuse, specular (both shadowed where the
// light casts), ambient.
template <class F>
PHONG_ALWAYS_INLINE void addLight(Terms<F>& sum, const ShadingLight& s, const LightFactors<F>& f, const SurfaceColours<F>& m,
                     Vec3<F> worldPos) {
    const Vec3<F> diffuseLight = f.diffuse * lanes3<F>(s.light.diffuse);
    const Vec3<F> specularLight = f.specular * lanes3<F>(s.light.specular);
    if (!s.shadow) {
        sum.diffuse += diffuseLight * m.md;
        sum.specular += specularLight * m.ms;
    } else { // issue 17: phong_lighting.glsl's PHONG_SHADOWS, on diffuse and specular only
        const F shadow = shadowFactor(*s.shadow, worldPos);
        Vec3<F> diffuse = diffuseLight * m.md;
        Vec3<F> specular = specularLight * m.ms;
        sum.diffuse += shadow * diffuse;
        sum.specular += shadow * specular;
    }
    sum.ambient += s.light.ambient * m.ma;
}

// The terms of every light, `first` being lights[0]'s factors (lightFactors) where there is one.
template <class F>
PHONG_ALWAYS_INLINE Terms<F> sumTerms(const LightFactors<F>* first, Vec3<F> n, Vec3<F> v, Vec3<F> worldPos,
                         const SurfaceColours<F>& m, std::span<const ShadingLight> lights) {
    Terms<F> sum;
    sum.diffuse = lanes3<F>(glm::vec3(0.0f));
    sum.specular = lanes3<F>(glm::vec3(0.0f));
    for (std::size_t i = 0; i < lights.size(); ++i)
        addLight(sum, lights[i],
                 i == 0 && first ? *first : lightFactors(lights[i], n, v, worldPos, m.sh, m.blinn), m, worldPos);
    sum.emissive = m.me;
    return sum;
}

// sumTerms of one light that casts no shadow, from its factors alone.
template <class F>
PHONG_ALWAYS_INLINE Terms<F> firstLightTerms(const LightFactors<F>& f, const SurfaceColours<F>& m,
                                             const ShadingLight& light) {
    Terms<F> sum;
    sum.diffuse = lanes3<F>(glm::vec3(0.0f));
    sum.specular = lanes3<F>(glm::vec3(0.0f));
    addLight(sum, light, f, m, Vec3<F>{}); // worldPos: read only for a shadow
    sum.emissive = m.me;
    return sum;
}

template <class F>
inline Terms<F> phongTerms(Vec3<F> n, Vec3<F> v, Vec3<F> worldPos, const SurfaceColours<F>& m,
                           std::span<const ShadingLight> lights) {
    return sumTerms<F>(nullptr, n, v, worldPos, m, lights);
}

} // namespace PHONG_SIMD_ISA

} // namespace phong::soft::quad
