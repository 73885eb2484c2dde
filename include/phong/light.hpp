// Light: the chapter's s-colours (sd, ss, sa) and where the light is.
#pragma once

#include <glm/glm.hpp>

namespace phong {

enum class LightType { Directional, Point, Spot };

struct Light {
    LightType type = LightType::Directional;
    glm::vec3 direction{1.0f, 1.0f, 1.0f}; // directional: world-space direction *to* the light
    glm::vec3 position{0.0f};              // point, spot: world-space position
    glm::vec3 diffuse{0.9f};               // sd
    glm::vec3 specular{1.0f};              // ss
    glm::vec3 ambient{0.2f};               // sa
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f}; // kc, kl, kq: 1/(kc + kl·d + kq·d²), point and spot
    glm::vec3 spotDirection{0.0f, -1.0f, 0.0f}; // spot: the direction the light shines
    float cosInner = 0.9f; // spot: full intensity inside this cone (cosine of the half angle)
    float cosOuter = 0.8f; // spot: zero outside this cone
    bool castsShadow = false; // directional, spot: a shadow map (RenderOptions::shadows turns on all)
};

} // namespace phong
