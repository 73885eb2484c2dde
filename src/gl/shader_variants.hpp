// From shaders/ to the sources one program compiles: consumes a shader file's name and a
// VariantKey (what the frame and the object fix: shading mode, per-term image, light set,
// specular model, sidedness, which maps exist, vertex colours); produces GLSL ES 3.00 text with the key's
// #defines after the #version line and every `#include "X.glsl"` line replaced by
// shaders/X.glsl. The gl back end caches one program per key (gl_renderer.cpp).
#pragma once

#include <phong/light.hpp>
#include <phong/renderer.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace phong::gl {

// Everything a program is specialized for. The defaults are the chapter's scene: one
// directional light, a colour map, the Phong specular, one-sided lighting. A feature that
// changes the shaders' text adds a field here (and to hash() and defines()).
struct VariantKey {
    Shading shading = Shading::Fragment;
    std::string aov; // a per-term image's name (src/soft/aov.hpp), or empty for the colour
    int lightCount = 1;
    std::array<LightType, 8> lightTypes{}; // the first lightCount are used (Directional = 0)
    bool blinn = false;
    bool twoSided = false;
    bool colorMap = true; // the object has the map: sampled, else its texel reads 1
    bool specularMap = false;
    bool emissiveMap = false;
    bool shadows = false;       // PHONG_SHADOWS in phong.frag: some light casts (shadow_pass.hpp)
    bool vertexColours = false; // PHONG_VERTEX_COLOURS: the mesh's a_colour multiplies md

    bool operator==(const VariantKey&) const = default;
    // The frame's part of the key: the light set, shading, specular model and sidedness.
    static VariantKey forFrame(std::span<const Light> lights, const RenderOptions& options, std::string_view aov);
};

struct VariantKeyHash {
    std::size_t operator()(const VariantKey& key) const;
};

// "PHONG_SHADING_FRAGMENT", "PHONG_SHADING_VERTEX", "PHONG_SHADING_NONE", "PHONG_SHADING_FLAT".
std::string_view shadingDefine(Shading shading);

// "diffuse" → "PHONG_AOV_DIFFUSE": the define that selects a per-term image (src/soft/aov.hpp's
// names) in phong.frag.
std::string aovDefine(std::string_view aov);

// The #define lines of a key, one per line, as inserted after #version.
std::string variantDefines(const VariantKey& key);

// A short name for messages: "PHONG_SHADING_FRAGMENT, 2 lights (directional, point), ...".
std::string variantName(const VariantKey& key);

// The complete source of `file` ("phong.vert" / "phong.frag") for `key`. Throws
// backendError if a file is not embedded or has no #version line.
std::string shaderVariant(std::string_view file, const VariantKey& key);
// The same for the chapter's scene (VariantKey's defaults) in `shading`, writing the term
// `aov` instead of the colour when it is not empty.
std::string shaderVariant(std::string_view file, Shading shading, std::string_view aov = {});

} // namespace phong::gl
