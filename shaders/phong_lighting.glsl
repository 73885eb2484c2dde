// The Phong lighting model of chapter IX in GLSL ES 3.00, line for line the same as
// src/shading/phong.hpp (keep the two side by side when changing either). Consumes the
// LightBlock uniform block (mirrored in C++ by src/shading/light_block.hpp) and the surface's
// colours; produces the four terms. Inserted into phong.vert and phong.frag where they say
// `#include "phong_lighting.glsl"`.
//
// The program is compiled for the scene (src/gl/shader_variants.cpp defines, after #version):
// PHONG_LIGHT_COUNT lights of the types PHONG_LIGHT_TYPES ("kDirectional, kPoint,"),
// PHONG_LIGHTS = "PHONG_LIGHT(0) PHONG_LIGHT(1) ...", one per light, and PHONG_BLINN and
// PHONG_TWO_SIDED as true or false. phong.hpp's loop over the lights is thus written out by
// the preprocessor, each light's type a constant, so only the code of its type runs (Mesa
// 22.3 neither unrolled a constant-count loop nor folded the types away: on a full-frame
// plane under 8 mixed lights that program took 1.2–1.35× as long).

const int kDirectional = 0;
const int kPoint = 1;
const int kSpot = 2;
const int kMaxLights = 8;

struct Light {
    vec3 direction;     // directional: world-space direction to the light
    int type;           // kDirectional, kPoint, kSpot
    vec3 position;      // point, spot: world-space position
    float cosInner;     // spot: full intensity inside this cone
    vec3 sd;            // diffuse colour
    float cosOuter;     // spot: zero outside this cone
    vec3 ss;            // specular colour
    vec3 sa;            // ambient colour
    vec3 attenuation;   // kc, kl, kq
    vec3 spotDirection; // spot: the direction the light shines
};

layout(std140) uniform LightBlock {
    int lightCount; // == PHONG_LIGHT_COUNT (kept for the block's layout)
    Light lights[kMaxLights];
};

// lights[i].type for i < PHONG_LIGHT_COUNT, compiled in; PHONG_LIGHT_TYPES ends in a comma,
// and one entry more keeps the array non-empty without lights (GLSL has no empty arrays).
const int kLightType[PHONG_LIGHT_COUNT + 1] = int[](PHONG_LIGHT_TYPES kDirectional);

// The material at one fragment: md = colour map × matDiffuse; in Fragment and Flat shading
// ms = specular map's red × matSpecular and me = emissive map × matEmissive (phong.frag).
struct SurfaceColours {
    vec3 md;
    vec3 ms;
    vec3 ma;
    vec3 me;
    float sh;
    bool blinn; // RenderOptions::specular == Blinn: (n·h)^sh instead of the chapter's (r·v)^sh
};

// The four terms, kept apart as phong.hpp keeps them.
struct Terms {
    vec3 diffuse;
    vec3 specular;
    vec3 ambient;
    vec3 emissive;
};

// r = 2n(n·l) − l: the light vector mirrored about the normal.
vec3 reflectToLight(vec3 n, vec3 l) { return 2.0 * n * dot(n, l) - l; }

// l (unit, pointing to the light) and the factor that scales sd and ss, at worldPos.
struct Incidence {
    vec3 l;
    float attenuation;
};

// `type` is light.type as a compile-time constant (kLightType[i]).
Incidence incidence(Light light, int type, vec3 worldPos) {
    if (type == kDirectional) return Incidence(normalize(light.direction), 1.0);
    vec3 toLight = light.position - worldPos;
    float d = length(toLight);
    Incidence inc = Incidence(toLight / d, 1.0 / (light.attenuation.x + light.attenuation.y * d + light.attenuation.z * d * d));
    if (type == kSpot)
        inc.attenuation *= smoothstep(light.cosOuter, light.cosInner, dot(-inc.l, normalize(light.spotDirection)));
    return inc;
}

// max(r·v, 0)^sh (pow(0, sh) = 0 for sh > 0).
float specularFactor(vec3 n, vec3 l, vec3 v, float sh) {
    vec3 r = reflectToLight(n, l);
    return pow(max(dot(r, v), 0.0), sh);
}

// Blinn-Phong: max(n·h, 0)^sh with the half vector h = normalize(l + v).
float blinnFactor(vec3 n, vec3 l, vec3 v, float sh) {
    vec3 h = normalize(l + v);
    return pow(max(dot(n, h), 0.0), sh);
}

// One light's terms (emissive excluded: it belongs to the surface, not the light).
Terms lightTerms(vec3 n, vec3 v, vec3 worldPos, SurfaceColours m, Light light, int type) {
    Incidence inc = incidence(light, type, worldPos);
    Terms t;
    t.diffuse = inc.attenuation * max(dot(n, inc.l), 0.0) * light.sd * m.md;
    float spec = m.blinn ? blinnFactor(n, inc.l, v, m.sh) : specularFactor(n, inc.l, v, m.sh);
    t.specular = inc.attenuation * spec * light.ss * m.ms;
    t.ambient = light.sa * m.ma;
    t.emissive = vec3(0.0);
    return t;
}

void addLight(inout Terms sum, Terms t) {
    sum.diffuse += t.diffuse;
    sum.specular += t.specular;
    sum.ambient += t.ambient;
}

// The chapter's fragment shader: n and v already re-normalized.
Terms phongTerms(vec3 n, vec3 v, vec3 worldPos, SurfaceColours m) {
    Terms sum = Terms(vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0));
    // for each light i < PHONG_LIGHT_COUNT:
#define PHONG_LIGHT(i) addLight(sum, lightTerms(n, v, worldPos, m, lights[i], kLightType[i]));
    PHONG_LIGHTS
#undef PHONG_LIGHT
    sum.emissive = m.me;
    return sum;
}

vec3 colourOf(Terms t) { return t.diffuse + t.specular + t.ambient + t.emissive; }

// Per-vertex lighting (PHONG_SHADING_VERTEX): without md,
//   d = Σ max(n·l,0)·sd·attenuation       s = Σ (specular + ambient) + emissive
struct VertexLighting {
    vec3 d;
    vec3 s;
};

VertexLighting vertexLighting(vec3 n, vec3 v, vec3 worldPos, SurfaceColours m) {
    SurfaceColours white = m;
    white.md = vec3(1.0);
    Terms t = phongTerms(n, v, worldPos, white);
    return VertexLighting(t.diffuse, t.specular + t.ambient + t.emissive);
}

vec3 vertexLitColour(VertexLighting lit, vec3 md) { return lit.d * md + lit.s; }

// The material uniforms: md's factor and the chapter's ms, ma, me, sh.
uniform vec3 matDiffuse;
uniform vec3 matSpecular;
uniform vec3 matAmbient;
uniform vec3 matEmissive;
uniform float matShininess;

// RenderOptions::specular == SpecularModel::Blinn, the same for every object of a frame.
const bool blinn = PHONG_BLINN;

// Flip the normal toward the viewer on back faces (RenderOptions::twoSided).
const bool twoSided = PHONG_TWO_SIDED;
