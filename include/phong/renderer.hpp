// Renderer: the seam between phong and its back ends (gl, soft). Callers never know which.
#pragma once

#include <phong/image.hpp>
#include <phong/scene.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace phong {

enum class Shading {
    Fragment, // the chapter's per-fragment lighting
    Vertex,   // per-vertex lighting: d and s interpolated, d ⊗ md + s per fragment
    None,     // texturing only: colour = md
    Flat,     // per-fragment lighting with the triangle's geometric normal
};

enum class Cull { None, Back, Front };

enum class SpecularModel {
    Phong, // the chapter's max(r·v, 0)^sh, r = 2n(n·l) − l
    Blinn, // Blinn-Phong: max(n·h, 0)^sh, h = normalize(l + v)
};

struct RenderOptions {
    int width = 800;
    int height = 600;
    Shading shading = Shading::Fragment;
    Cull cull = Cull::None;
    SpecularModel specular = SpecularModel::Phong;
    bool twoSided = false; // flip the normal toward the viewer on back faces
    int threads = 0;       // soft back end; 0 = all cores
    // Image quality beyond the chapter (issue 17). msaa 1 is the chapter's one sample per
    // pixel; 4 is 4× multisampling at llvmpipe's sample positions, shaded once per pixel.
    int msaa = 1;
    // Every directional and spot light casts a shadow (Light::castsShadow selects single
    // lights); point lights do not cast yet. shadowSize: the shadow map's width and height.
    bool shadows = false;
    int shadowSize = 2048;
};

struct StageTimes {
    double vertexMs = 0, geometryMs = 0, shadowMs = 0, tileMs = 0;
};

// What the last frame did, counted by the back end as it rendered (`phong bench` prints them).
// The soft back end fills every field; a back end that does not count (gl) returns zeros.
struct RenderStats {
    std::uint64_t trianglesIn = 0;         // Σ the objects' mesh triangles, as submitted
    std::uint64_t trianglesRasterized = 0; // after culling and clipping: what setup handed the rasterizer
    std::uint64_t tileTriangles = 0;       // (triangle, tile) pairs binned: the rasterizer's work items
    // Pixels that ran the fragment shader. Soft shades each covered pixel once, with the
    // triangle that won the depth test, so this is the number of covered pixels.
    std::uint64_t fragmentsShaded = 0;
    // Wall time of each pass of the frame, in milliseconds (soft): the vertex stage, geometry
    // (primitive assembly, clipping, setup and binning), shadow maps, and the tiles (rasterizer,
    // fragment stage, framebuffer). A measurement, not a counter: it varies from frame to frame.
    StageTimes stages;
};

class Renderer {
public:
    virtual ~Renderer() = default;
    // Renders one frame into `target` (RGBA8, top row first), resized to the options' size.
    // Its storage is reused when it already has that size, so a frame loop that passes the
    // same Image allocates nothing; every pixel is written. Throws phong::Error on failure.
    virtual void render(const Scene& scene, const RenderOptions& options, Image& target) = 0;
    // The same into a new Image.
    Image render(const Scene& scene, const RenderOptions& options) {
        Image image;
        render(scene, options, image);
        return image;
    }
    // "gl: <GL_RENDERER string>" or "soft: <SIMD level>, N threads" — for bench and --verbose.
    virtual std::string description() const = 0;
    // The counters of the last render() (zeros before the first, or where not counted).
    virtual RenderStats lastStats() const { return {}; }
};

std::unique_ptr<Renderer> makeGlRenderer();   // throws phong::Error (exit 4) if EGL/GLES fail
std::unique_ptr<Renderer> makeSoftRenderer();

} // namespace phong
