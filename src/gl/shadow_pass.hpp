// Shadow maps on the gl back end (issue 17): consumes the scene, the render options and a
// callback that draws one object's mesh; produces one DEPTH_COMPONENT24 texture per casting
// light, rendered from the light's camera (src/scene/shadow_frustum.hpp) with
// glPolygonOffset(kOffsetFactor, kOffsetUnits), and binds them where phong.frag's
// sampler2DShadow array (PHONG_SHADOWS) reads them: LINEAR filtering with
// COMPARE_REF_TO_TEXTURE / LEQUAL, CLAMP_TO_EDGE — GL's 2×2 percentage-closer filtering.
#pragma once

#include "gl/program.hpp"
#include "scene/shadow_frustum.hpp"

#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace phong::gl {

// Light i's map is on texture unit kShadowMapUnit + i.
inline constexpr GLuint kShadowMapUnit = 3;

// `text` (a shader variant) with `#define NAME 1` after its #version line.
std::string withDefine(std::string text, std::string_view name);

class ShadowMaps {
  public:
    ShadowMaps() = default;
    ~ShadowMaps();
    ShadowMaps(const ShadowMaps&) = delete;
    ShadowMaps& operator=(const ShadowMaps&) = delete;

    // Renders the map of every light that casts (shadow::casts); restores the framebuffer
    // binding and viewport it found. `drawMesh` draws an object's mesh (attribute 0 = position).
    void render(const Scene& scene, const RenderOptions& options, const std::function<void(const Object&)>& drawMesh);
    // Binds the maps to their units and sets a shadow program's lightShadow[] and shadowMat[].
    void use(const PhongProgram& p) const;
    // Whether the last render() drew any map.
    bool any() const { return any_; }

  private:
    void ensureTargets(int size, std::size_t count);
    void release();

    Program depth_;
    GLint worldMat_ = -1, viewMat_ = -1, projMat_ = -1;
    GLuint fbo_ = 0;
    std::vector<GLuint> textures_;
    int size_ = 0;
    std::vector<std::optional<shadow::LightCamera>> cameras_; // per light; empty where it casts none
    bool any_ = false;
};

} // namespace phong::gl
