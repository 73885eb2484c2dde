// The pixel probe ("explain this pixel"): the chapter's numbers for one real fragment, by the
// soft back end's rules — for `phong probe` and the tests.
//
// Consumes: a Scene, RenderOptions and a pixel (top-left origin, as in the PNG).
// Produces: which object and triangle won the depth test there, the interpolants (perspective-
//           correct, before and after normalization), l, r, h and the dot products per light,
//           the four terms per light and summed, and the colour before and after quantization.
//
// It reuses the stages whose interfaces are settled — vertex stage, primitive assembly (clipper
// and setup), the rasterizer on the pixel's one tile, and the sampler — and then evaluates the
// winner's interpolants at the pixel centre and the Phong model in scalar code with phong.hpp's
// functions, so each number is one a reader can check by hand.
#pragma once

#include "shading/phong.hpp"

#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace phong::soft {

struct LightProbe {
    glm::vec3 l{0.0f};        // to the light, unit
    glm::vec3 r{0.0f};        // 2n(n·l) − l
    glm::vec3 h{0.0f};        // normalize(l + v) (Blinn-Phong's half vector)
    float nDotL = 0.0f, rDotV = 0.0f, nDotH = 0.0f;
    float attenuation = 1.0f; // point and spot lights; 1 for the sun
    float shadow = 1.0f;      // issue 17: the shadow factor (1 where the light casts none), in terms
    shading::Terms terms;     // diffuse, specular, ambient of this light (emissive is the surface's)
};

struct PixelProbe {
    int x = 0, y = 0;        // top-left origin
    int glY = 0;             // GL window row (y up), the row the pipeline works in
    bool covered = false;    // false: the pixel shows the background
    Shading shading = Shading::Fragment;
    bool blinn = false;

    std::uint32_t object = 0, triangle = 0; // Scene::objects index, triangle index in its mesh
    std::uint32_t vertices[3] = {0, 0, 0};  // the triangle's mesh vertex indices
    glm::vec3 barycentric{0.0f};            // perspective-correct, of those three vertices
    bool front = true;                      // counter-clockwise in window coordinates
    float depth = 0.0f;                     // z_w in [0, 1] (window depth)
    float w = 1.0f;                         // clip-space w (1 / interpolated 1/w)

    glm::vec3 worldPos{0.0f};
    glm::vec3 vNormal{0.0f}, n{0.0f}; // v_normal as interpolated; n after normalize (and flips)
    glm::vec3 vView{0.0f}, v{0.0f};   // v_view as interpolated; v after normalize
    glm::vec2 uv{0.0f};
    shading::SurfaceColours material; // md (texel × factor), ms, ma, me, sh
    glm::vec3 vertexD{0.0f}, vertexS{0.0f}; // Shading::Vertex: the interpolated d and s

    std::vector<LightProbe> lights;
    shading::Terms terms;       // summed over the lights, emissive once
    glm::vec3 colour{0.0f};     // before clamping and quantization
    std::uint8_t rgba8[4] = {0, 0, 0, 0}; // the PNG's pixel
};

// One frame's geometry (vertex stage, assembly) run once, for probing many pixels: the per-term
// images (aov.hpp) probe every pixel. The last tile's depth test is kept, so pixels walked tile
// by tile rasterize each tile once.
class ProbeFrame {
public:
    ProbeFrame(const Scene& scene, const RenderOptions& options);
    ~ProbeFrame();
    ProbeFrame(const ProbeFrame&) = delete;
    ProbeFrame& operator=(const ProbeFrame&) = delete;

    // Throws usageError (exit 2) when (x, y) is outside the image.
    PixelProbe probe(int x, int y);

private:
    struct State;
    std::unique_ptr<State> state_;
};

// ProbeFrame(scene, options).probe(x, y).
PixelProbe probePixel(const Scene& scene, const RenderOptions& options, int x, int y);

} // namespace phong::soft
