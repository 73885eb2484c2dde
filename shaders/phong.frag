#version 300 es
// The chapter's fragment shader. Consumes the interpolated varyings, the colour, specular and
// emissive maps and the LightBlock; produces the clamped colour. One of
// PHONG_SHADING_FRAGMENT | _VERTEX | _NONE | _FLAT is defined after the #version line
// (src/gl/shader_variants.cpp), and phong_lighting.glsl is inserted at the #include.
precision highp float;
precision highp int;
#include "phong_lighting.glsl"

// highp: with lowp llvmpipe filters in half floats, and the soft back end would not match.
// A material without a map gets a 1x1 white texture, so the factor alone remains.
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
#if defined(PHONG_SHADING_VERTEX)
in vec3 v_d;
in vec3 v_s;
in vec3 v_dBack;
in vec3 v_sBack;
#endif

out vec4 fragColor;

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

void main() {
    vec3 md = texture(colorMap, v_texCoord).rgb * matDiffuse;
#if defined(PHONG_SHADING_NONE)
    vec3 colour = md;
#elif defined(PHONG_SHADING_VERTEX)
    bool back = twoSided && !gl_FrontFacing;
    VertexLighting lit = back ? VertexLighting(v_dBack, v_sBack) : VertexLighting(v_d, v_s);
    vec3 colour = vertexLitColour(lit, md);
#else
    vec3 n = surfaceNormal();
    vec3 v = normalize(v_view);
    vec3 ms = texture(specularMap, v_texCoord).r * matSpecular;
    vec3 me = texture(emissiveMap, v_texCoord).rgb * matEmissive;
    SurfaceColours m = SurfaceColours(md, ms, matAmbient, me, matShininess, blinn);
    vec3 colour = colourOf(phongTerms(n, v, v_worldPos, m));
#endif
    fragColor = vec4(clamp(colour, 0.0, 1.0), 1.0);
}
