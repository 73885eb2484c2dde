// One frame with OpenGL ES 3.0 (see gl_renderer.hpp): target and state, the light block, then
// the objects batched — sorted by program and texture set so that each program is bound and
// given the frame's uniforms once, and maps are bound only when the set changes — and the
// readback. Every stage ends in checkGl so that a failure names where it happened.
#include "gl/gl_renderer.hpp"

#include "gl/gl_error.hpp"
#include "shading/faces.hpp"
#include "shading/light_block.hpp"

#include <phong/error.hpp>
#include <phong/limits.hpp>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <map>
#include <string_view>
#include <utility>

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

GlRenderer::GlRenderer() : GlRenderer(std::make_unique<EglPlatform>()) {}

GlRenderer::GlRenderer(InCurrentContext) : GlRenderer(std::unique_ptr<EglPlatform>()) {}

GlRenderer::GlRenderer(std::unique_ptr<EglPlatform> platform) : platform_(std::move(platform)) {
    makeCurrent();
    description_ = "gl: " + glString(GL_RENDERER);
    glGenBuffers(1, &lightBuffer_);
    glBindBuffer(GL_UNIFORM_BUFFER, lightBuffer_);
    glBufferData(GL_UNIFORM_BUFFER, sizeof(shading::LightBlockStd140), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    checkGl("creating the light uniform buffer");
}

GlRenderer::~GlRenderer() {
    // The members' GL objects die after this body; they belong to this context.
    makeCurrent();
    glDeleteBuffers(1, &lightBuffer_);
}

void GlRenderer::makeCurrent() {
    if (platform_) platform_->makeCurrent();
}

PhongProgram& GlRenderer::program(const VariantKey& key) {
    auto found = programs_.find(key);
    if (found == programs_.end()) found = programs_.emplace(key, compilePhongProgram(key)).first;
    return found->second;
}

bool GlRenderer::shadowsOn(const RenderOptions& options) const {
    return shadowMaps_.any() && (options.shading == Shading::Fragment || options.shading == Shading::Flat);
}

void GlRenderer::renderShadowMaps(const Scene& scene, const RenderOptions& options) {
    shadowMaps_.render(scene, options, [this](const Object& object) { meshFor(object, Shading::Fragment).draw(); });
}

void GlRenderer::beginFrame(const RenderOptions& options, const glm::vec4& clearColour) {
    glViewport(0, 0, options.width, options.height);
    glDisable(GL_DITHER); // both back ends round the same way (DESIGN.md §2)
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    setCulling(options.cull);
    glClearColor(clearColour.r, clearColour.g, clearColour.b, clearColour.a);
    glClearDepthf(1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    checkGl("clearing the framebuffer");
}

void GlRenderer::uploadLights(const Scene& scene) {
    shading::LightBlockStd140 block = shading::makeLightBlock(scene.lights);
    glBindBuffer(GL_UNIFORM_BUFFER, lightBuffer_);
    glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof block, &block);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightBlockBinding, lightBuffer_);
    checkGl("uploading the light block");
}

void GlRenderer::useProgram(const PhongProgram& p, const Scene& scene, const RenderOptions& options) {
    float aspect = float(options.width) / float(options.height);
    glm::mat4 projMat = scene.camera.projection(aspect);
    glm::mat4 viewMat = scene.camera.view();
    glUseProgram(p.program.name());
    glUniformMatrix4fv(p.projMat, 1, GL_FALSE, glm::value_ptr(projMat));
    glUniformMatrix4fv(p.viewMat, 1, GL_FALSE, glm::value_ptr(viewMat));
    glUniform3fv(p.eyePos, 1, glm::value_ptr(scene.camera.eye));
    glUniform1f(p.cameraNear, scene.camera.near); // location -1 (ignored) but in per-term programs
    glUniform1f(p.cameraFar, scene.camera.far);
    if (shadowsOn(options)) shadowMaps_.use(p);
    checkGl("setting the frame's uniforms");
}

std::vector<GlRenderer::Draw> GlRenderer::drawList(const Scene& scene, const RenderOptions& options,
                                                   const VariantKey& frame) const {
    // Vertex shading lights with the material's factors and None reads no light: neither
    // samples the specular or emissive map, so those stay out of the set and are not bound.
    bool readsMaps = frame.shading == Shading::Fragment || frame.shading == Shading::Flat;
    std::vector<Draw> draws;
    std::map<std::array<const Texture*, 3>, int> setIndex; // in order of first appearance
    for (const Object& object : scene.objects) {
        if (!object.mesh) continue;
        const Material& m = object.material;
        Draw draw{frame, 0, &object, {m.diffuseMap, nullptr, nullptr}};
        if (readsMaps) {
            draw.maps[1] = m.specularMap;
            draw.maps[2] = m.emissiveMap;
        }
        draw.key.colorMap = draw.maps[0] != nullptr;
        draw.key.specularMap = draw.maps[1] != nullptr;
        draw.key.emissiveMap = draw.maps[2] != nullptr;
        draw.key.twoSided = shading::litTwoSided(m, options);
        draw.key.vertexColours = shading::hasVertexColours(*object.mesh, "gl");
        std::array<const Texture*, 3> key{draw.maps[0].get(), draw.maps[1].get(), draw.maps[2].get()};
        draw.textureSet = setIndex.emplace(key, int(setIndex.size())).first->second;
        draws.push_back(std::move(draw));
    }
    // Stable: objects that share maps keep their scene order, and the first object's set
    // comes first, so the frame is the same from run to run.
    std::stable_sort(draws.begin(), draws.end(),
                     [](const Draw& a, const Draw& b) { return a.textureSet < b.textureSet; });
    return draws;
}

void GlRenderer::bindMaps(const Draw& draw) {
    // Every upload first: uploadTexture binds (and unbinds) on the active unit, which would
    // clear a map bound there just before.
    std::array<const GpuTexture*, 3> gpu{};
    for (std::size_t i = 0; i < 3; ++i)
        if (draw.maps[i]) gpu[i] = &textures_.get(draw.maps[i], [](const Texture& t) { return uploadTexture(t); });
    constexpr GLuint units[3] = {kColorMapUnit, kSpecularMapUnit, kEmissiveMapUnit};
    for (std::size_t i = 0; i < 3; ++i)
        if (gpu[i]) gpu[i]->bind(units[i]);
}

const GpuMesh& GlRenderer::meshFor(const Object& object, Shading shading) {
    if (shading != Shading::Flat) return meshes_.get(object.mesh, [](const Mesh& m) { return uploadIndexed(m); });
    auto upload = [&](const Mesh& m) { return FlatMesh{uploadFlat(m, object.world), object.world}; };
    FlatMesh& flat = flatMeshes_.get(object.mesh, upload);
    if (flat.world != object.world) flat = upload(*object.mesh);
    return flat.mesh;
}

namespace {

bool sameFactors(const Material& a, const Material& b) {
    return a.diffuse == b.diffuse && a.specular == b.specular && a.ambient == b.ambient && a.emissive == b.emissive &&
           a.shininess == b.shininess;
}

} // namespace

void GlRenderer::drawObject(const PhongProgram& p, const Object& object, const Material* previous, Shading shading) {
    const GpuMesh& mesh = meshFor(object, shading);
    glm::mat3 normalMat = glm::transpose(glm::inverse(glm::mat3(object.world)));
    glUniformMatrix4fv(p.worldMat, 1, GL_FALSE, glm::value_ptr(object.world));
    glUniformMatrix3fv(p.normalMat, 1, GL_FALSE, glm::value_ptr(normalMat));
    const Material& m = object.material;
    if (!previous || !sameFactors(m, *previous)) {
        glUniform3fv(p.matDiffuse, 1, glm::value_ptr(m.diffuse));
        glUniform3fv(p.matSpecular, 1, glm::value_ptr(m.specular));
        glUniform3fv(p.matAmbient, 1, glm::value_ptr(m.ambient));
        glUniform3fv(p.matEmissive, 1, glm::value_ptr(m.emissive));
        glUniform1f(p.matShininess, m.shininess);
    }
    mesh.draw();
    checkGl("drawing mesh '" + object.mesh->name + "'");
}

void GlRenderer::render(const Scene& scene, const RenderOptions& options, Image& target) {
    // Another renderer may have made its own context current since the last frame.
    makeCurrent();
    checkFramebufferSize("--size", options.width, options.height); // before GL allocates it
    checkTriangleCount(scene.objects);
    shadow::checkQualityOptions(options);
    framebuffer_.bind(options.width, options.height, GL_RGBA8, options.msaa);
    drawFrame(scene, options);
    framebuffer_.readBack(target);
}

void GlRenderer::drawFrame(const Scene& scene, const RenderOptions& options) {
    renderShadowMaps(scene, options);
    beginFrame(options, scene.background);
    drawScene(scene, options, {});
}

namespace {

bool hasExtension(std::string_view name) {
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const GLubyte* e = glGetStringi(GL_EXTENSIONS, GLuint(i));
        if (e && name == reinterpret_cast<const char*>(e)) return true;
    }
    return false;
}

} // namespace

std::vector<FloatImage> GlRenderer::renderAovs(const Scene& scene, const RenderOptions& options,
                                               std::span<const std::string_view> aovs) {
    makeCurrent();
    // ES 3.0 can sample float textures but not render to them without this extension.
    if (!hasExtension("GL_EXT_color_buffer_float"))
        throw backendError("gl: per-term images need GL_EXT_color_buffer_float, which " + description_ +
                           " lacks; use --backend soft");
    checkFramebufferSize("--size", options.width, options.height);
    checkTriangleCount(scene.objects);
    shadow::checkQualityOptions(options);
    renderShadowMaps(scene, options); // per-term images are one sample per pixel
    std::vector<FloatImage> images;
    for (std::string_view aov : aovs) {
        aovFramebuffer_.bind(options.width, options.height, GL_RGBA32F);
        beginFrame(options, glm::vec4(0.0f)); // alpha 0: the background
        drawScene(scene, options, aov);
        images.push_back(aovFramebuffer_.readBackFloat());
    }
    return images;
}

void GlRenderer::drawScene(const Scene& scene, const RenderOptions& options, std::string_view aov) {
    uploadLights(scene);
    VariantKey frame = VariantKey::forFrame(scene.lights, options, aov);
    frame.shadows = shadowsOn(options);
    std::vector<Draw> draws = drawList(scene, options, frame);
    const PhongProgram* bound = nullptr;
    const Draw* last = nullptr;  // the previous draw with the bound program
    Cull culling = options.cull; // as beginFrame set it
    for (const Draw& draw : draws) {
        if (Cull c = shading::cullFor(draw.object->material, options); c != culling) setCulling(culling = c);
        const PhongProgram& p = program(draw.key);
        if (&p != bound) {
            useProgram(p, scene, options);
            last = nullptr; // a program's material uniforms are its own
        }
        if (!last || last->textureSet != draw.textureSet) bindMaps(draw);
        drawObject(p, *draw.object, last ? &last->object->material : nullptr, options.shading);
        bound = &p;
        last = &draw;
    }
    glUseProgram(0);
    meshes_.evictExpired();
    flatMeshes_.evictExpired();
    textures_.evictExpired();
}

} // namespace phong::gl

namespace phong {

std::unique_ptr<Renderer> makeGlRenderer() { return std::make_unique<gl::GlRenderer>(); }

} // namespace phong
