// The minimal OpenGL ES 3.0 program (see baseline_gles.hpp): the chapter's two shaders as
// GLSL strings, one program per shading it can draw, a vertex array and a texture per
// resource, an FBO, and per frame: clear, draw each object, glReadPixels.
#include "baseline/baseline_gles.hpp"

#include "gl/egl_platform.hpp"
#include "gl/gl_error.hpp"

#include <phong/error.hpp>

#include <GLES3/gl3.h>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <map>
#include <memory>
#include <vector>

namespace phong::baseline {

namespace {

// The chapter's vertex shader. Two departures, both so that the image equals phong's gl
// back end's byte for byte: the normal matrix comes from the CPU (as phong computes it)
// rather than inverse() per vertex, and v_normal is not normalized here (the fragment
// shader re-normalizes it either way).
constexpr const char* kVertexShader = R"(#version 300 es
uniform mat4 worldMat, viewMat, projMat;
uniform mat3 normalMat;
uniform vec3 eyePos;
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 texCoord;
out vec3 v_normal, v_view;
out vec2 v_texCoord;
void main() {
    vec4 worldPos = worldMat * vec4(position, 1.0);
    v_normal = normalMat * normal;
    v_view = normalize(eyePos - worldPos.xyz);
    v_texCoord = texCoord;
    gl_Position = projMat * viewMat * worldPos;
}
)";

// The chapter's fragment shader: one directional light, the colour map as md, the Phong
// terms. highp, as phong's: llvmpipe filters a mediump sampler in half floats.
constexpr const char* kFragmentShader = R"(#version 300 es
precision highp float;
uniform highp sampler2D colorMap;
uniform vec3 matSpec, matAmbi, matEmit;
uniform float matSh;
uniform vec3 srcDiff, srcSpec, srcAmbi;
uniform vec3 lightDir;
in vec3 v_normal, v_view;
in vec2 v_texCoord;
layout(location = 0) out vec4 fragColor;
void main() {
    vec3 normal = normalize(v_normal);
    vec3 view = normalize(v_view);
    vec3 light = normalize(lightDir);
    vec3 matDiff = texture(colorMap, v_texCoord).rgb;
    vec3 diff = max(dot(normal, light), 0.0) * srcDiff * matDiff;
    vec3 refl = 2.0 * normal * dot(normal, light) - light;
    vec3 spec = pow(max(dot(refl, view), 0.0), matSh) * srcSpec * matSpec;
    vec3 ambi = srcAmbi * matAmbi;
    fragColor = vec4(diff + spec + ambi + matEmit, 1.0);
}
)";

// The chapter's texturing-only shader (slide "Texturing and lighting"): colour = md.
constexpr const char* kTexturingShader = R"(#version 300 es
precision highp float;
uniform highp sampler2D colorMap;
in vec3 v_normal, v_view;
in vec2 v_texCoord;
layout(location = 0) out vec4 fragColor;
void main() {
    fragColor = vec4(texture(colorMap, v_texCoord).rgb, 1.0);
}
)";

GLuint compile(GLenum stage, const char* source) {
    GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[512] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        glDeleteShader(shader);
        std::replace(std::begin(log), std::end(log), '\n', ' ');
        throw backendError(std::string("baseline: compiling a shader failed: ") + log);
    }
    return shader;
}

GLuint link(const char* fragmentSource) {
    GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader), fs = compile(GL_FRAGMENT_SHADER, fragmentSource);
    GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) throw backendError("baseline: linking the chapter's program failed");
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "colorMap"), 0);
    glUseProgram(0);
    return program;
}

bool isWhite(glm::vec3 c) { return c == glm::vec3(1.0f); }

} // namespace

std::optional<std::string> cannotDraw(const Scene& scene, const RenderOptions& options) {
    if (options.shading != Shading::Fragment && options.shading != Shading::None)
        return "it runs the chapter's per-fragment shader (or its texturing-only one), not this --shading";
    if (options.specular != SpecularModel::Phong) return "it has the chapter's (r.v)^sh specular only";
    if (options.twoSided) return "it lights one side only";
    if (options.msaa > 1) return "it draws one sample per pixel";
    if (options.shadows) return "it casts no shadows";
    if (scene.lights.size() != 1 || scene.lights[0].type != LightType::Directional)
        return std::to_string(scene.lights.size()) + " lights: it has one directional light";
    if (scene.lights[0].castsShadow) return "it casts no shadows";
    for (const Object& object : scene.objects) {
        const Mesh& mesh = *object.mesh;
        const Material& m = object.material;
        if (m.specularMap || m.emissiveMap) return "a specular or emissive map: it samples the colour map only";
        if (!isWhite(m.diffuse)) return "a diffuse factor: its md is the colour map's texel";
        if (mesh.normals.size() != mesh.positions.size() || mesh.uvs.size() != mesh.positions.size())
            return "mesh '" + mesh.name + "' lacks normals or uvs";
    }
    return std::nullopt;
}

namespace {

struct GpuMesh {
    GLuint vao = 0, vertices = 0, indices = 0;
    GLsizei count = 0;
};

class BaselineRenderer final : public Baseline {
  public:
    BaselineRenderer() {
        platform_.makeCurrent();
        programs_[0] = link(kFragmentShader);
        programs_[1] = link(kTexturingShader);
        const GLubyte* name = glGetString(GL_RENDERER);
        description_ = std::string("baseline: ") + (name ? reinterpret_cast<const char*>(name) : "(unknown)");
        gl::checkGl("baseline: creating the programs");
    }
    ~BaselineRenderer() override;

    using Renderer::render;
    void render(const Scene& scene, const RenderOptions& options, Image& target) override {
        frame(scene, options, target);
        flipRows(target);
    }
    void frame(const Scene& scene, const RenderOptions& options, Image& target) override;
    std::string description() const override { return description_; }

  private:
    void bindTarget(int width, int height);
    void setFrameUniforms(GLuint program, const Scene& scene, const RenderOptions& options);
    void drawObject(GLuint program, const Object& object);
    const GpuMesh& meshOf(const std::shared_ptr<const Mesh>& mesh);
    GLuint textureOf(const std::shared_ptr<const Texture>& texture);

    gl::EglPlatform platform_; // first: destroyed last
    std::string description_;
    GLuint programs_[2] = {};
    GLuint fbo_ = 0, colour_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
    // Held by shared_ptr so that an address is never reused while its GL copy lives.
    std::map<std::shared_ptr<const Mesh>, GpuMesh> meshes_;
    std::map<std::shared_ptr<const Texture>, GLuint> textures_;
};

BaselineRenderer::~BaselineRenderer() {
    platform_.makeCurrent();
    for (auto& [mesh, gpu] : meshes_) {
        glDeleteVertexArrays(1, &gpu.vao);
        glDeleteBuffers(1, &gpu.vertices);
        glDeleteBuffers(1, &gpu.indices);
    }
    for (auto& [texture, name] : textures_) glDeleteTextures(1, &name);
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &colour_);
    glDeleteRenderbuffers(1, &depth_);
    for (GLuint p : programs_) glDeleteProgram(p);
}

void BaselineRenderer::bindTarget(int width, int height) {
    if (fbo_ && width == width_ && height == height_) {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        return;
    }
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &colour_);
    glDeleteRenderbuffers(1, &depth_);
    glGenRenderbuffers(1, &colour_);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw backendError("baseline: the RGBA8 + DEPTH_COMPONENT24 framebuffer is incomplete");
    width_ = width;
    height_ = height;
}

// Interleaved position, normal, uv (locations 0, 1, 2) and 32-bit indices.
const GpuMesh& BaselineRenderer::meshOf(const std::shared_ptr<const Mesh>& mesh) {
    auto found = meshes_.find(mesh);
    if (found != meshes_.end()) return found->second;
    std::vector<float> vertices;
    vertices.reserve(mesh->positions.size() * 8);
    for (std::size_t i = 0; i < mesh->positions.size(); ++i) {
        const glm::vec3 &p = mesh->positions[i], &n = mesh->normals[i];
        const glm::vec2& uv = mesh->uvs[i];
        vertices.insert(vertices.end(), {p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y});
    }
    GpuMesh gpu;
    gpu.count = GLsizei(mesh->indices.size());
    glGenVertexArrays(1, &gpu.vao);
    glBindVertexArray(gpu.vao);
    glGenBuffers(1, &gpu.vertices);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vertices);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &gpu.indices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh->indices.size() * sizeof(std::uint32_t)),
                 mesh->indices.data(), GL_STATIC_DRAW);
    const GLsizei stride = 8 * sizeof(float);
    const int sizes[3] = {3, 3, 2}, offsets[3] = {0, 3, 6};
    for (GLuint location = 0; location < 3; ++location) {
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(location, sizes[location], GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<const void*>(std::size_t(offsets[location]) * sizeof(float)));
    }
    glBindVertexArray(0);
    gl::checkGl("baseline: uploading mesh '" + mesh->name + "'");
    return meshes_.emplace(mesh, gpu).first->second;
}

// Every level of phong's own mip chain (never glGenerateMipmap), trilinear, REPEAT: what the
// gl back end uploads, so both sample the same texels.
GLuint BaselineRenderer::textureOf(const std::shared_ptr<const Texture>& texture) {
    auto found = textures_.find(texture);
    if (found != textures_.end()) return found->second;
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (std::size_t k = 0; k < texture->levels.size(); ++k) {
        const Image& level = texture->levels[k];
        glTexImage2D(GL_TEXTURE_2D, GLint(k), GL_RGBA8, level.width, level.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     level.pixels.data());
    }
    const bool repeat = texture->wrap == Wrap::Repeat;
    const GLint minFilter[] = {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_NEAREST};
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(texture->levels.size() - 1));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minFilter[int(texture->filter)]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, texture->filter == Filter::Nearest ? GL_NEAREST : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    gl::checkGl("baseline: uploading texture '" + texture->name + "'");
    return textures_.emplace(texture, name).first->second;
}

void BaselineRenderer::setFrameUniforms(GLuint program, const Scene& scene, const RenderOptions& options) {
    auto at = [program](const char* name) { return glGetUniformLocation(program, name); };
    const glm::mat4 projMat = scene.camera.projection(float(options.width) / float(options.height));
    const glm::mat4 viewMat = scene.camera.view();
    const Light& light = scene.lights[0];
    glUniformMatrix4fv(at("projMat"), 1, GL_FALSE, glm::value_ptr(projMat));
    glUniformMatrix4fv(at("viewMat"), 1, GL_FALSE, glm::value_ptr(viewMat));
    glUniform3fv(at("eyePos"), 1, glm::value_ptr(scene.camera.eye));
    glUniform3fv(at("lightDir"), 1, glm::value_ptr(light.direction));
    glUniform3fv(at("srcDiff"), 1, glm::value_ptr(light.diffuse));
    glUniform3fv(at("srcSpec"), 1, glm::value_ptr(light.specular));
    glUniform3fv(at("srcAmbi"), 1, glm::value_ptr(light.ambient));
}

void BaselineRenderer::drawObject(GLuint program, const Object& object) {
    auto at = [program](const char* name) { return glGetUniformLocation(program, name); };
    const Material& m = object.material;
    const glm::mat3 normalMat = glm::transpose(glm::inverse(glm::mat3(object.world)));
    glUniformMatrix4fv(at("worldMat"), 1, GL_FALSE, glm::value_ptr(object.world));
    glUniformMatrix3fv(at("normalMat"), 1, GL_FALSE, glm::value_ptr(normalMat));
    glUniform3fv(at("matSpec"), 1, glm::value_ptr(m.specular));
    glUniform3fv(at("matAmbi"), 1, glm::value_ptr(m.ambient));
    glUniform3fv(at("matEmit"), 1, glm::value_ptr(m.emissive));
    glUniform1f(at("matSh"), m.shininess);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, textureOf(m.diffuseMap ? m.diffuseMap : whiteTexture()));
    const GpuMesh& mesh = meshOf(object.mesh);
    glBindVertexArray(mesh.vao);
    glDrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
}

void BaselineRenderer::frame(const Scene& scene, const RenderOptions& options, Image& target) {
    if (std::optional<std::string> why = cannotDraw(scene, options))
        throw usageError("--backends baseline: cannot draw this scene: " + *why);
    platform_.makeCurrent();
    bindTarget(options.width, options.height);
    glViewport(0, 0, options.width, options.height);
    glDisable(GL_DITHER);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glFrontFace(GL_CCW);
    if (options.cull == Cull::None)
        glDisable(GL_CULL_FACE);
    else
        glEnable(GL_CULL_FACE), glCullFace(options.cull == Cull::Back ? GL_BACK : GL_FRONT);
    const glm::vec4& bg = scene.background;
    glClearColor(bg.r, bg.g, bg.b, bg.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const GLuint program = programs_[options.shading == Shading::None ? 1 : 0];
    glUseProgram(program);
    setFrameUniforms(program, scene, options);
    for (const Object& object : scene.objects) drawObject(program, object);
    target.resize(options.width, options.height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, options.width, options.height, GL_RGBA, GL_UNSIGNED_BYTE, target.pixels.data());
    gl::checkGl("baseline: drawing the frame");
}

} // namespace

void flipRows(Image& image) {
    const std::size_t rowBytes = std::size_t(image.width) * 4;
    for (int y = 0; y < image.height / 2; ++y)
        std::swap_ranges(image.at(0, y), image.at(0, y) + rowBytes, image.at(0, image.height - 1 - y));
}

std::unique_ptr<Baseline> makeBaselineRenderer() { return std::make_unique<BaselineRenderer>(); }

} // namespace phong::baseline
