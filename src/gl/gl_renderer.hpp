// The driver half of the gl back end: consumes a Scene and RenderOptions; produces the frame
// as a phong::Image, drawn with OpenGL ES 3.0 in an EglPlatform's context. makeGlRenderer()
// of include/phong/renderer.hpp returns one of these.
#pragma once

#include "gl/egl_platform.hpp"
#include "gl/fbo.hpp"
#include "gl/gpu_cache.hpp"
#include "gl/mesh_buffers.hpp"
#include "gl/program.hpp"
#include "gl/texture_upload.hpp"

#include <phong/renderer.hpp>

#include <array>
#include <optional>
#include <string>

namespace phong::gl {

class GlRenderer final : public Renderer {
  public:
    GlRenderer(); // throws backendError if no OpenGL ES 3.0 context can be made
    ~GlRenderer() override;

    Image render(const Scene& scene, const RenderOptions& options) override;
    std::string description() const override { return description_; }

    // How many meshes and textures the caches hold (for tests of the cache).
    std::size_t cachedMeshes() const { return meshes_.size(); }
    std::size_t cachedTextures() const { return textures_.size(); }

  private:
    // Shading::Flat's de-indexed copy depends on the world matrix it was made with.
    struct FlatMesh {
        GpuMesh mesh;
        glm::mat4 world{1.0f};
    };

    PhongProgram& program(Shading shading);
    void beginFrame(const Scene& scene, const RenderOptions& options);
    void setFrameUniforms(const PhongProgram& p, const Scene& scene, const RenderOptions& options);
    void drawObject(const PhongProgram& p, const Object& object, Shading shading);
    const GpuMesh& meshFor(const Object& object, Shading shading);

    EglPlatform platform_; // first member: destroyed last, after every GL object
    std::string description_;
    Framebuffer framebuffer_;
    GLuint lightBuffer_ = 0;
    std::array<std::optional<PhongProgram>, 4> programs_; // one per Shading, compiled on first use
    GpuCache<Mesh, GpuMesh> meshes_;
    GpuCache<Mesh, FlatMesh> flatMeshes_;
    GpuCache<Texture, GpuTexture> textures_;
};

} // namespace phong::gl
