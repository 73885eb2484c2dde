#version 300 es
// The shadow map's depth pass (src/gl/shadow_pass.cpp): gl_Position from the light's camera,
// written exactly as phong.vert writes the eye's, so that the soft back end's vertex stage
// (given the light's matrices) computes the same window coordinates.
uniform mat4 worldMat;
uniform mat4 viewMat;
uniform mat4 projMat;

layout(location = 0) in vec3 a_position;

void main() {
    vec4 worldPos = worldMat * vec4(a_position, 1.0);
    gl_Position = projMat * viewMat * worldPos;
}
