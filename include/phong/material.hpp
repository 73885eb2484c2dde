// Material: the chapter's m-colours (md, ms, ma, me) and shininess sh.
#pragma once

#include <phong/texture.hpp>

#include <glm/glm.hpp>

#include <memory>

namespace phong {

struct Material {
    std::shared_ptr<const Texture> diffuseMap;  // md = texel.rgb × diffuse; null = white
    std::shared_ptr<const Texture> specularMap; // ms = texel.r × specular (a grey map); null = 1
    std::shared_ptr<const Texture> emissiveMap; // me = texel.rgb × emissive; null = 1
    glm::vec3 diffuse{1.0f};                   // md factor (MTL Kd)
    glm::vec3 specular{1.0f};                  // ms (MTL Ks)
    glm::vec3 ambient{0.2f};                   // ma (MTL Ka)
    glm::vec3 emissive{0.0f};                  // me (MTL Ke)
    float shininess = 3.0f;                    // sh (MTL Ns), > 0
    float opacity = 1.0f;                      // MTL d (or 1 − Tr): read and kept, not drawn yet
    // glTF doubleSided: lit two-sided (the normal flipped toward the viewer on back faces, as
    // RenderOptions::twoSided does for every object) and never face-culled.
    bool doubleSided = false;
};

} // namespace phong
