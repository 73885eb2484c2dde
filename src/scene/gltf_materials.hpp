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

namespace phong::gltf {

class MaterialReader {
  public:
    explicit MaterialReader(GltfDocument& doc) : doc_(doc) {}
    // materials[index], or glTF's default material for a primitive that names none.
    Material material(std::optional<std::size_t> index);

  private:
    std::shared_ptr<const Texture> texture(const json::Value& textureInfo);
    Image image(std::size_t index);

    GltfDocument& doc_;
    std::map<std::pair<std::size_t, Wrap>, std::shared_ptr<const Texture>> textures_; // by image and wrap
};

// The metallic-roughness → Blinn-Phong rule, shared with its test.
float shininessFromRoughness(float roughness); // sh = 2/roughness⁴ − 2, clamped to [1, 1000]
glm::vec3 specularFromMetallic(glm::vec3 baseColour, float metallic); // mix(0.04, base, metallic)

} // namespace phong::gltf
