// One frame with OpenGL ES 3.0 (see gl_renderer.hpp): target, state, uniforms, one draw per
// object, readback. Every stage ends in checkGl so that a failure names where it happened.
#include "gl/gl_renderer.hpp"

#include "gl/gl_error.hpp"
#include "shading/light_block.hpp"

#include <phong/error.hpp>

#include <glm/gtc/type_ptr.hpp>

namespace phong::gl {

namespace {

std::string glString(GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "(unknown)";
}

void setCulling(Cull cull) {
    glFrontFace(GL_CCW); // counter-clockwise = front, as Mesh's indices are wound
    if (cull == Cull::None) {
        glDisable(GL_CULL_FACE);
        return;
    }
    glEnable(GL_CULL_FACE);
    glCullFace(cull == Cull::Back ? GL_BACK : GL_FRONT);
}

} // namespace

GlRenderer::GlRenderer() {
    platform_.makeCurrent();
    description_ = "gl: " + glString(GL_RENDERER);
    glGenBuffers(1, &lightBuffer_);
    glBindBuffer(GL_UNIFORM_BUFFER, lightBuffer_);
    glBufferData(GL_UNIFORM_BUFFER, sizeof(shading::LightBlockStd140), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    checkGl("creating the light uniform buffer");
}

GlRenderer::~GlRenderer() {
    // The members' GL objects die after this body; they belong to this context.
    platform_.makeCurrent();
    glDeleteBuffers(1, &lightBuffer_);
}

PhongProgram& GlRenderer::program(Shading shading) {
    std::optional<PhongProgram>& slot = programs_[std::size_t(shading)];
    if (!slot) slot = compilePhongProgram(shading);
    return *slot;
}

void GlRenderer::beginFrame(const Scene& scene, const RenderOptions& options) {
    framebuffer_.bind(options.width, options.height);
    glViewport(0, 0, options.width, options.height);
    glDisable(GL_DITHER); // both back ends round the same way (DESIGN.md §2)
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    setCulling(options.cull);
    glClearColor(scene.background.r, scene.background.g, scene.background.b, scene.background.a);
    glClearDepthf(1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    checkGl("clearing the framebuffer");
}

void GlRenderer::setFrameUniforms(const PhongProgram& p, const Scene& scene, const RenderOptions& options) {
    shading::LightBlockStd140 block = shading::makeLightBlock(scene.lights);
    glBindBuffer(GL_UNIFORM_BUFFER, lightBuffer_);
    glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof block, &block);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightBlockBinding, lightBuffer_);

    float aspect = float(options.width) / float(options.height);
    glm::mat4 projMat = scene.camera.projection(aspect);
    glm::mat4 viewMat = scene.camera.view();
    glUseProgram(p.program.name());
    glUniformMatrix4fv(p.projMat, 1, GL_FALSE, glm::value_ptr(projMat));
    glUniformMatrix4fv(p.viewMat, 1, GL_FALSE, glm::value_ptr(viewMat));
    glUniform3fv(p.eyePos, 1, glm::value_ptr(scene.camera.eye));
    glUniform1i(p.twoSided, options.twoSided ? 1 : 0);
    checkGl("setting the frame's uniforms");
}

const GpuMesh& GlRenderer::meshFor(const Object& object, Shading shading) {
    if (shading != Shading::Flat) return meshes_.get(object.mesh, [](const Mesh& m) { return uploadIndexed(m); });
    auto upload = [&](const Mesh& m) { return FlatMesh{uploadFlat(m, object.world), object.world}; };
    FlatMesh& flat = flatMeshes_.get(object.mesh, upload);
    if (flat.world != object.world) flat = upload(*object.mesh);
    return flat.mesh;
}

void GlRenderer::drawObject(const PhongProgram& p, const Object& object, Shading shading) {
    const GpuMesh& mesh = meshFor(object, shading);
    const std::shared_ptr<const Texture>& map =
        object.material.diffuseMap ? object.material.diffuseMap : whiteTexture();
    textures_.get(map, [](const Texture& t) { return uploadTexture(t); }).bind(0);

    const Material& m = object.material;
    glm::mat3 normalMat = glm::transpose(glm::inverse(glm::mat3(object.world)));
    glUniformMatrix4fv(p.worldMat, 1, GL_FALSE, glm::value_ptr(object.world));
    glUniformMatrix3fv(p.normalMat, 1, GL_FALSE, glm::value_ptr(normalMat));
    glUniform3fv(p.matDiffuse, 1, glm::value_ptr(m.diffuse));
    glUniform3fv(p.matSpecular, 1, glm::value_ptr(m.specular));
    glUniform3fv(p.matAmbient, 1, glm::value_ptr(m.ambient));
    glUniform3fv(p.matEmissive, 1, glm::value_ptr(m.emissive));
    glUniform1f(p.matShininess, m.shininess);
    mesh.draw();
    checkGl("drawing mesh '" + object.mesh->name + "'");
}

Image GlRenderer::render(const Scene& scene, const RenderOptions& options) {
    // Another renderer may have made its own context current since the last frame.
    platform_.makeCurrent();
    beginFrame(scene, options);
    const PhongProgram& p = program(options.shading);
    setFrameUniforms(p, scene, options);
    for (const Object& object : scene.objects)
        if (object.mesh) drawObject(p, object, options.shading);
    glUseProgram(0);
    Image image = framebuffer_.readBack();
    meshes_.evictExpired();
    flatMeshes_.evictExpired();
    textures_.evictExpired();
    return image;
}

} // namespace phong::gl

namespace phong {

std::unique_ptr<Renderer> makeGlRenderer() { return std::make_unique<gl::GlRenderer>(); }

} // namespace phong
