#version 300 es
// The shadow map's depth pass writes depth only (no colour attachment).
precision highp float;

void main() {}
