#version 300 es
// The chapter's fragment shader. Consumes the interpolated varyings, the colour, specular and
// emissive maps and the LightBlock; produces the clamped colour — or, with PHONG_AOV and one
// PHONG_AOV_<TERM> defined, that term unclamped as src/soft/aov.hpp defines it. One of
// PHONG_SHADING_FRAGMENT | _VERTEX | _NONE | _FLAT is defined after the #version line
// (src/gl/shader_variants.cpp), with PHONG_COLOR_MAP, PHONG_SPECULAR_MAP, PHONG_EMISSIVE_MAP
// (1 where the object has that map, else 0), PHONG_VERTEX_COLOURS where the mesh has colours,
// and the light set (phong_lighting.glsl), and phong_lighting.glsl is inserted at the #include.
precision highp float;
precision highp int;
#include "phong_lighting.glsl"

// highp: with lowp llvmpipe filters in half floats, and the soft back end would not match.
// A map the object lacks is not sampled: its texel reads 1 (what a white texel gives, so
// the factor alone remains, exactly).
uniform highp sampler2D colorMap;    // md = texel.rgb × matDiffuse
uniform highp sampler2D specularMap; // ms = texel.r × matSpecular (a grey map)
uniform highp sampler2D emissiveMap; // me = texel.rgb × matEmissive

in vec3 v_normal;
in vec3 v_view;
in vec2 v_texCoord;
in vec3 v_worldPos;
#if defined(PHONG_SHADING_FLAT)
flat in vec3 v_flatNormal;
#endif
#if defined(PHONG_VERTEX_COLOURS) && !defined(PHONG_SHADING_VERTEX)
in vec3 v_colour; // md = texel × matDiffuse × v_colour
#endif
#if defined(PHONG_SHADING_VERTEX)
in vec3 v_d;
in vec3 v_s;
in vec3 v_dBack;
in vec3 v_sBack;
#endif

out vec4 fragColor;

vec3 colorTexel() {
#if PHONG_COLOR_MAP
    return texture(colorMap, v_texCoord).rgb;
#else
    return vec3(1.0);
#endif
}

float specularTexel() {
#if PHONG_SPECULAR_MAP
    return texture(specularMap, v_texCoord).r;
#else
    return 1.0;
#endif
}

vec3 emissiveTexel() {
#if PHONG_EMISSIVE_MAP
    return texture(emissiveMap, v_texCoord).rgb;
#else
    return vec3(1.0);
#endif
}

// n, re-normalized; flat shading's normal is already unit length (normalize(cross(...)) on
// the CPU, as the soft back end computes it) and is used as it is.
vec3 surfaceNormal() {
#if defined(PHONG_SHADING_FLAT)
    vec3 n = v_flatNormal;
#else
    vec3 n = normalize(v_normal);
#endif
    return (twoSided && !gl_FrontFacing) ? -n : n;
}

#if defined(PHONG_AOV)
uniform float cameraNear; // Camera::near, Camera::far: the depth term's range
uniform float cameraFar;

// Vertex lighting's d ⊗ md + s split into the four terms, as src/soft/probe.cpp splits it:
// ambient and emissive are constant over the triangle, the rest of s is the specular.
Terms vertexTerms(VertexLighting lit, vec3 md) {
    vec3 ambient = vec3(0.0);
    for (int i = 0; i < PHONG_LIGHT_COUNT; ++i) ambient += lights[i].sa * matAmbient;
    return Terms(lit.d * md, lit.s - ambient - matEmissive, ambient, matEmissive);
}

// The term PHONG_AOV_<TERM> names; `lit` is false in Shading::None, which has no n, v or light
// (the soft probe leaves them zero).
vec3 aovValue(Terms t, vec3 n, vec3 v, bool lit) {
#if defined(PHONG_AOV_COLOUR) // the colour before the clamp: EXR and 16-bit PNG output
    return colourOf(t);
#elif defined(PHONG_AOV_DIFFUSE)
    return t.diffuse;
#elif defined(PHONG_AOV_SPECULAR)
    return t.specular;
#elif defined(PHONG_AOV_AMBIENT)
    return t.ambient;
#elif defined(PHONG_AOV_EMISSIVE)
    return t.emissive;
#elif defined(PHONG_AOV_NORMAL)
    return n;
#elif defined(PHONG_AOV_VIEW)
    return v;
#elif defined(PHONG_AOV_DEPTH)
    // gl_FragCoord.w = 1 / clip w, and clip w is the eye depth.
    return vec3((1.0 / gl_FragCoord.w - cameraNear) / (cameraFar - cameraNear));
#elif defined(PHONG_AOV_UV)
    return vec3(v_texCoord, 0.0);
#elif defined(PHONG_AOV_SHADOW) // the first light's shadow factor; 1 without shadows
#if defined(PHONG_SHADOWS)
    return vec3(PHONG_LIGHT_COUNT > 0 ? shadowFactor(0, v_worldPos) : 1.0);
#else
    return vec3(1.0);
#endif
#else // reflect, ndotl, rdotv: of the first light
    if (!lit || PHONG_LIGHT_COUNT == 0) return vec3(0.0);
    vec3 l = incidence(lights[0], kLightType[0], v_worldPos).l;
    vec3 r = reflectToLight(n, l);
#if defined(PHONG_AOV_REFLECT)
    return r;
#elif defined(PHONG_AOV_NDOTL)
    return vec3(dot(n, l));
#else
    return vec3(dot(r, v));
#endif
#endif
}

void main() {
    vec3 md = colorTexel() * matDiffuse;
#if defined(PHONG_VERTEX_COLOURS) && !defined(PHONG_SHADING_VERTEX)
    md *= v_colour; // Shading::Vertex has it in v_d already
#endif
#if defined(PHONG_SHADING_NONE)
    vec3 term = aovValue(Terms(md, vec3(0.0), vec3(0.0), vec3(0.0)), vec3(0.0), vec3(0.0), false);
#else
    vec3 n = surfaceNormal();
    vec3 v = normalize(v_view);
#if defined(PHONG_SHADING_VERTEX)
    bool back = twoSided && !gl_FrontFacing;
    Terms t = vertexTerms(back ? VertexLighting(v_dBack, v_sBack) : VertexLighting(v_d, v_s), md);
#else
    vec3 ms = specularTexel() * matSpecular;
    vec3 me = emissiveTexel() * matEmissive;
    Terms t = phongTerms(n, v, v_worldPos, SurfaceColours(md, ms, matAmbient, me, matShininess, blinn));
#endif
    vec3 term = aovValue(t, n, v, true);
#endif
    fragColor = vec4(term, 1.0);
}
#else
void main() {
    vec3 md = colorTexel() * matDiffuse;
#if defined(PHONG_VERTEX_COLOURS) && !defined(PHONG_SHADING_VERTEX)
    md *= v_colour; // Shading::Vertex has it in v_d already
#endif
#if defined(PHONG_SHADING_NONE)
    vec3 colour = md;
#elif defined(PHONG_SHADING_VERTEX)
    bool back = twoSided && !gl_FrontFacing;
    VertexLighting lit = back ? VertexLighting(v_dBack, v_sBack) : VertexLighting(v_d, v_s);
    vec3 colour = vertexLitColour(lit, md);
#else
    vec3 n = surfaceNormal();
    vec3 v = normalize(v_view);
    vec3 ms = specularTexel() * matSpecular;
    vec3 me = emissiveTexel() * matEmissive;
    SurfaceColours m = SurfaceColours(md, ms, matAmbient, me, matShininess, blinn);
    vec3 colour = colourOf(phongTerms(n, v, v_worldPos, m));
#endif
    fragColor = vec4(clamp(colour, 0.0, 1.0), 1.0);
}
#endif
