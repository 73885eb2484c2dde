// glTF materials → the chapter's Phong material. Consumes materials, textures, samplers and
// images (PNG/JPEG by file, data: URI or bufferView); produces phong::Materials whose
// textures are shared between materials that name the same image. The mapping is in
// docs/design-notes.md ("glTF materials in Phong terms").
#pragma once

#include "scene/gltf_document.hpp"

#include <phong/material.hpp>

#include <map>
#include <memory>
#include <utility>

namespace phong {
class LoadWarnings;
}

namespace phong::gltf {

class MaterialReader {
  public:
    MaterialReader(GltfDocument& doc, LoadWarnings& warnings) : doc_(doc), warnings_(warnings) {}
    // materials[index], or glTF's default material for a primitive that names none.
    Material material(std::optional<std::size_t> index);

  private:
    std::shared_ptr<const Texture> texture(const json::Value& textureInfo);
    Image image(std::size_t index);

    GltfDocument& doc_;
    LoadWarnings& warnings_;
    std::map<std::pair<std::size_t, Wrap>, std::shared_ptr<const Texture>> textures_; // by image and wrap
};

// The metallic-roughness → Phong rule (gltf_materials.cpp says why), shared with its test.
struct PhongTerms {
    glm::vec3 md{1.0f}, ms{0.0f};
    float sh = 1.0f;
};
PhongTerms phongFromMetallicRoughness(glm::vec3 base, float metallic, float roughness);
float shininessFromRoughness(float roughness);                        // sh = 2/roughness⁴ − 2, clamped to [1, 1000]
glm::vec3 specularFromMetallic(glm::vec3 baseColour, float metallic); // mix(0.04, base, metallic)

} // namespace phong::gltf
