#version 300 es
// The chapter's vertex shader. Consumes one vertex (object space) and the transforms;
// produces gl_Position and the varyings the fragment shader lights with. The gl back end
// prepends one of PHONG_SHADING_FRAGMENT | _VERTEX | _NONE | _FLAT after the #version line
// (src/gl/shader_variants.cpp), PHONG_VERTEX_COLOURS where the mesh has colours, and inserts
// phong_lighting.glsl at the #include.
#include "phong_lighting.glsl"

uniform mat4 worldMat;
uniform mat4 viewMat;
uniform mat4 projMat;
uniform mat3 normalMat; // transpose(inverse(mat3(worldMat))), computed on the CPU
uniform vec3 eyePos;

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texCoord;
layout(location = 3) in vec3 a_flatNormal; // PHONG_SHADING_FLAT: the triangle's world-space normal
#if defined(PHONG_VERTEX_COLOURS)
layout(location = 4) in vec3 a_colour; // the vertex colour, md's third factor
#endif

out vec3 v_normal;
out vec3 v_view;
out vec2 v_texCoord;
out vec3 v_worldPos;
#if defined(PHONG_SHADING_FLAT)
flat out vec3 v_flatNormal;
#endif
#if defined(PHONG_VERTEX_COLOURS) && !defined(PHONG_SHADING_VERTEX)
out vec3 v_colour;
#endif
#if defined(PHONG_SHADING_VERTEX)
// d and s of phong.hpp's vertexLighting, interpolated unclamped; the back-face pair is
// lit with the flipped normal for twoSided, since only the fragment knows its facing.
out vec3 v_d;
out vec3 v_s;
out vec3 v_dBack;
out vec3 v_sBack;
#endif

void main() {
    vec4 worldPos = worldMat * vec4(a_position, 1.0);
    gl_Position = projMat * viewMat * worldPos;
    v_normal = normalMat * a_normal;
    v_view = normalize(eyePos - worldPos.xyz);
    v_texCoord = a_texCoord;
    v_worldPos = worldPos.xyz;
#if defined(PHONG_SHADING_FLAT)
    v_flatNormal = a_flatNormal;
#endif
#if defined(PHONG_VERTEX_COLOURS) && !defined(PHONG_SHADING_VERTEX)
    v_colour = a_colour;
#endif
#if defined(PHONG_SHADING_VERTEX)
    // The vertex stage's n and v are unit length, as the fragment stage's are.
    vec3 n = normalize(v_normal);
    // The specular and emissive maps are not read here: per-vertex lighting uses the
    // material's factors alone (rule shared with src/soft/vertex_stage.cpp).
    SurfaceColours m = SurfaceColours(vec3(1.0), matSpecular, matAmbient, matEmissive, matShininess, blinn);
    VertexLighting front = vertexLighting(n, v_view, worldPos.xyz, m);
#if defined(PHONG_VERTEX_COLOURS)
    // md's vertex factor goes into d here: md itself (the colour map) is per fragment.
    front.d *= a_colour;
#endif
    v_d = front.d;
    v_s = front.s;
    VertexLighting back = front;
    if (twoSided) back = vertexLighting(-n, v_view, worldPos.xyz, m);
#if defined(PHONG_VERTEX_COLOURS)
    if (twoSided) back.d *= a_colour;
#endif
    v_dBack = back.d;
    v_sBack = back.s;
#endif
}
