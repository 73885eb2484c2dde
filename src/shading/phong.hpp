// The Phong lighting model of chapter IX, written once in C++ with the chapter's names.
// shaders/phong.frag and shaders/phong.vert say the same thing in GLSL ES 3.00, line by line:
// keep the two side by side when changing either.
//
//   diffuse  = max(n·l, 0) · sd ⊗ md
//   specular = max(r·v, 0)^sh · ss ⊗ ms        r = 2n(n·l) − l
//   ambient  = sa ⊗ ma
//   emissive = me
//   colour   = diffuse + specular + ambient + emissive          (⊗ = component-wise)
//
// Several lights sum their diffuse + specular + ambient; emissive is added once. Point and
// spot lights attenuate diffuse and specular by 1/(kc + kl·d + kq·d²); spot lights also by
// smoothstep(cosOuter, cosInner, −l·spotDir). The formulas are literal, as the chapter's
// shader is: specular is not gated by n·l > 0. `--specular blinn` puts Blinn-Phong's
// max(n·h, 0)^sh, h = normalize(l + v), in place of max(r·v, 0)^sh.
#pragma once

#include <phong/light.hpp>

#include <glm/glm.hpp>

#include <cmath>
#include <span>

namespace phong::shading {

using glm::vec3;

// The material at one fragment. md = colour map texel.rgb × diffuse factor; in Fragment and
// Flat shading ms = specular map texel.r × specular factor and me = emissive map texel.rgb ×
// emissive factor (a missing map reads 1), all sampled at the same uv. Vertex shading lights
// with the factors alone (no map is read per vertex); None shows md alone.
struct SurfaceColours {
    vec3 md{1.0f};
    vec3 ms{1.0f};
    vec3 ma{0.2f};
    vec3 me{0.0f};
    float sh = 3.0f;
    bool blinn = false; // RenderOptions::specular == Blinn: (n·h)^sh instead of the chapter's (r·v)^sh
};

// The four terms, kept apart so that tests and the probe can look at each one.
struct Terms {
    vec3 diffuse{0.0f};
    vec3 specular{0.0f};
    vec3 ambient{0.0f};
    vec3 emissive{0.0f};
    vec3 colour() const { return diffuse + specular + ambient + emissive; }
};

// r = 2n(n·l) − l: the light vector mirrored about the normal.
inline vec3 reflectToLight(vec3 n, vec3 l) { return 2.0f * n * glm::dot(n, l) - l; }

// GLSL's smoothstep, spelt out so that both sides clamp the same way.
inline float smoothstep(float edge0, float edge1, float x) {
    float t = glm::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// l (unit, pointing to the light) and the factor that scales sd and ss, at worldPos.
struct Incidence {
    vec3 l{0.0f, 1.0f, 0.0f};
    float attenuation = 1.0f;
};

inline Incidence incidence(const Light& light, vec3 worldPos) {
    if (light.type == LightType::Directional) return {glm::normalize(light.direction), 1.0f};
    vec3 toLight = light.position - worldPos;
    float d = glm::length(toLight);
    Incidence in{toLight / d, 1.0f / (light.attenuation.x + light.attenuation.y * d + light.attenuation.z * d * d)};
    if (light.type == LightType::Spot)
        in.attenuation *= smoothstep(light.cosOuter, light.cosInner, glm::dot(-in.l, glm::normalize(light.spotDirection)));
    return in;
}

// max(r·v, 0)^sh, as GLSL's pow would give it (pow(0, sh) = 0 for sh > 0).
inline float specularFactor(vec3 n, vec3 l, vec3 v, float sh) {
    vec3 r = reflectToLight(n, l);
    return std::pow(glm::max(glm::dot(r, v), 0.0f), sh);
}

// Blinn-Phong (`--specular blinn`): max(n·h, 0)^sh with the half vector h = normalize(l + v).
// At equal sh its highlight is wider than Phong's: n·h = cos(θ/2) where r·v = cos θ.
inline float blinnFactor(vec3 n, vec3 l, vec3 v, float sh) {
    vec3 h = glm::normalize(l + v);
    return std::pow(glm::max(glm::dot(n, h), 0.0f), sh);
}

// One light's terms (emissive excluded: it belongs to the surface, not the light).
inline Terms lightTerms(vec3 n, vec3 v, vec3 worldPos, const SurfaceColours& m, const Light& light) {
    Incidence in = incidence(light, worldPos);
    Terms t;
    t.diffuse = in.attenuation * glm::max(glm::dot(n, in.l), 0.0f) * light.diffuse * m.md;
    float spec = m.blinn ? blinnFactor(n, in.l, v, m.sh) : specularFactor(n, in.l, v, m.sh);
    t.specular = in.attenuation * spec * light.specular * m.ms;
    t.ambient = light.ambient * m.ma;
    return t;
}

// The chapter's fragment shader: n and v already re-normalized.
inline Terms phongTerms(vec3 n, vec3 v, vec3 worldPos, const SurfaceColours& m, std::span<const Light> lights) {
    Terms sum;
    for (const Light& light : lights) {
        Terms t = lightTerms(n, v, worldPos, m, light);
        sum.diffuse += t.diffuse;
        sum.specular += t.specular;
        sum.ambient += t.ambient;
    }
    sum.emissive = m.me;
    return sum;
}

// Per-vertex lighting (`--shading vertex`): the vertex stage computes, without md,
//   d = Σ max(n·l,0)·sd·attenuation       s = Σ (specular + ambient) + emissive
// the rasterizer interpolates d and s unclamped, and the fragment stage outputs d ⊗ md + s.
struct VertexLighting {
    vec3 d{0.0f};
    vec3 s{0.0f};
};

inline VertexLighting vertexLighting(vec3 n, vec3 v, vec3 worldPos, const SurfaceColours& m,
                                     std::span<const Light> lights) {
    SurfaceColours white = m;
    white.md = vec3(1.0f);
    Terms t = phongTerms(n, v, worldPos, white, lights);
    return {t.diffuse, t.specular + t.ambient + t.emissive};
}

inline vec3 vertexLitColour(const VertexLighting& lit, vec3 md) { return lit.d * md + lit.s; }

// Flat shading's n (`--shading flat`): the triangle's world-space geometric normal for
// counter-clockwise winding, from its corners wi = vec3(worldMat · vec4(pi, 1)). Both back
// ends compute it on the CPU with this function and use it without re-normalizing.
inline vec3 flatNormal(vec3 w0, vec3 w1, vec3 w2) { return glm::normalize(glm::cross(w1 - w0, w2 - w0)); }

// clamp(colour, 0, 1) → unorm8, round to nearest even (llvmpipe's cvtps2dq).
inline std::uint8_t toUnorm8(float c) {
    float x = glm::clamp(c, 0.0f, 1.0f) * 255.0f;
    return static_cast<std::uint8_t>(std::nearbyint(x));
}

} // namespace phong::shading
