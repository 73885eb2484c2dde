// The driver half of the gl back end: consumes a Scene and RenderOptions; produces the frame
// as a phong::Image (or per-term FloatImages, `render --aov`), drawn with OpenGL ES 3.0 in an
// EglPlatform's context, the objects batched by texture set, each drawn with the program
// compiled for what the frame and its material use (VariantKey). makeGlRenderer() of
// include/phong/renderer.hpp returns one of these.
#pragma once

#include "gl/egl_platform.hpp"
#include "gl/fbo.hpp"
#include "gl/gpu_cache.hpp"
#include "gl/mesh_buffers.hpp"
#include "gl/program.hpp"
#include "gl/shadow_pass.hpp"
#include "gl/texture_upload.hpp"

#include <phong/renderer.hpp>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace phong::gl {

class GlRenderer final : public Renderer {
  public:
    GlRenderer(); // throws backendError if no OpenGL ES 3.0 context can be made
    // Draws in whatever context is current on the calling thread (a GLFW window's, a WebGL
    // canvas's) instead of making its own; the viewer calls draw() with it.
    struct InCurrentContext {};
    explicit GlRenderer(InCurrentContext);
    ~GlRenderer() override;

    using Renderer::render;
    void render(const Scene& scene, const RenderOptions& options, Image& target) override;
    std::string description() const override { return description_; }
    // One frame into the framebuffer bound now (a window's default one), viewport
    // options.width × options.height, without reading it back.
    void drawFrame(const Scene& scene, const RenderOptions& options);

    // Per-term images by the gl back end, one frame each into an RGBA32F target: `aovs` are
    // src/soft/aov.hpp's names ("diffuse", ..., "uv") and the values are the ones it defines,
    // unclamped, alpha 1 where a triangle covers the pixel and 0 on the background. Throws
    // backendError when the context lacks EXT_color_buffer_float.
    std::vector<FloatImage> renderAovs(const Scene& scene, const RenderOptions& options,
                                       std::span<const std::string_view> aovs);

    // How many meshes and textures the caches hold (for tests of the cache).
    std::size_t cachedMeshes() const { return meshes_.size(); }
    std::size_t cachedTextures() const { return textures_.size(); }

  private:
    // Shading::Flat's de-indexed copy depends on the world matrix it was made with.
    struct FlatMesh {
        GpuMesh mesh;
        glm::mat4 world{1.0f};
    };

    // One object's draw: its program's key, its texture set (colour, specular, emissive map;
    // null where the object has none or the program reads none) numbered in order of first
    // appearance, which is the sort key (the set decides which maps the program samples).
    struct Draw {
        VariantKey key;
        int textureSet = 0;
        const Object* object = nullptr;
        std::array<std::shared_ptr<const Texture>, 3> maps;
    };

    explicit GlRenderer(std::unique_ptr<EglPlatform> platform);
    void makeCurrent();
    PhongProgram& program(const VariantKey& key); // compiled on first use, then cached
    // Whether this frame's programs read shadow maps: some light casts, and the mode lights
    // per fragment (vertex lighting sums the lights per vertex; None has none).
    bool shadowsOn(const RenderOptions& options) const;
    void renderShadowMaps(const Scene& scene, const RenderOptions& options);
    void beginFrame(const RenderOptions& options, const glm::vec4& clearColour);
    // The frame's draws with the colour program, or the one writing the term `aov`.
    void drawScene(const Scene& scene, const RenderOptions& options, std::string_view aov);
    void uploadLights(const Scene& scene);
    void useProgram(const PhongProgram& p, const Scene& scene, const RenderOptions& options);
    std::vector<Draw> drawList(const Scene& scene, const RenderOptions& options, const VariantKey& frame) const;
    void bindMaps(const Draw& draw);
    // `previous`: the material of the last draw with this program, whose factors are still set.
    void drawObject(const PhongProgram& p, const Object& object, const Material* previous, Shading shading);
    const GpuMesh& meshFor(const Object& object, Shading shading);

    std::unique_ptr<EglPlatform>
        platform_; // first member: destroyed last, after every GL object; null when InCurrentContext
    std::string description_;
    Framebuffer framebuffer_;
    Framebuffer aovFramebuffer_; // RGBA32F, for renderAovs
    GLuint lightBuffer_ = 0;
    std::unordered_map<VariantKey, PhongProgram, VariantKeyHash> programs_;
    GpuCache<Mesh, GpuMesh> meshes_;
    GpuCache<Mesh, FlatMesh> flatMeshes_;
    GpuCache<Texture, GpuTexture> textures_;
    ShadowMaps shadowMaps_; // issue 17: the casting lights' depth maps of the current frame
};

} // namespace phong::gl
