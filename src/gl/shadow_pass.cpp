// The depth pass of each casting light (see shadow_pass.hpp).
#include "gl/shadow_pass.hpp"

#include "gl/gl_error.hpp"
#include "gl/shader_source.hpp"
#include "scene/assets.hpp"
#include "shading/light_block.hpp"

#include <phong/error.hpp>

#include <glm/gtc/type_ptr.hpp>

namespace phong::gl {

std::string withDefine(std::string text, std::string_view name) {
    std::size_t eol = text.find('\n');
    text.insert(eol == std::string::npos ? text.size() : eol + 1, "#define " + std::string(name) + " 1\n");
    return text;
}

ShadowMaps::~ShadowMaps() { release(); }

void ShadowMaps::release() {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (!textures_.empty()) glDeleteTextures(GLsizei(textures_.size()), textures_.data());
    fbo_ = 0;
    textures_.clear();
    size_ = 0;
}

namespace {

GLuint depthTexture(int size) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size, size, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

} // namespace

void ShadowMaps::ensureTargets(int size, std::size_t count) {
    if (size != size_) release();
    if (!depth_.name()) {
        std::string vs(shaderSource("shadow_depth.vert")), fs(shaderSource("shadow_depth.frag"));
        if (vs.empty() || fs.empty()) throw backendError("gl: the shadow depth shaders are not embedded in the binary");
        depth_ = compileProgram(vs, fs, "shadow depth program");
        worldMat_ = depth_.uniform("worldMat");
        viewMat_ = depth_.uniform("viewMat");
        projMat_ = depth_.uniform("projMat");
    }
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (size > maxSize)
        throw backendError("gl: --shadow-size " + std::to_string(size) + " is above GL_MAX_TEXTURE_SIZE " +
                           std::to_string(maxSize));
    if (!fbo_) glGenFramebuffers(1, &fbo_);
    while (textures_.size() < count) textures_.push_back(depthTexture(size));
    size_ = size;
    checkGl("creating the shadow maps");
}

void ShadowMaps::render(const Scene& scene, const RenderOptions& options,
                        const std::function<void(const Object&)>& drawMesh) {
    cameras_.assign(scene.lights.size(), std::nullopt);
    any_ = false;
    if (!shadow::anyCasts(scene, options) || scene.objects.empty()) return;
    GLint previousFbo = 0, viewport[4] = {};
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previousFbo);
    glGetIntegerv(GL_VIEWPORT, viewport);
    ensureTargets(options.shadowSize, scene.lights.size());
    const Bounds box = bounds(scene.objects);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, size_, size_);
    glDisable(GL_CULL_FACE); // both faces cast: closed meshes and open planes alike
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(shadow::kOffsetFactor, shadow::kOffsetUnits);
    glUseProgram(depth_.name());
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        if (!shadow::casts(scene.lights[i], options)) continue;
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, textures_[i], 0);
        GLenum none = GL_NONE;
        glDrawBuffers(1, &none);
        if (GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER); status != GL_FRAMEBUFFER_COMPLETE)
            throw backendError("gl: the shadow map framebuffer is incomplete (status " + std::to_string(status) + ")");
        glClearDepthf(1.0f);
        glClear(GL_DEPTH_BUFFER_BIT);
        shadow::LightCamera cam = shadow::lightCamera(scene.lights[i], box);
        glUniformMatrix4fv(viewMat_, 1, GL_FALSE, glm::value_ptr(cam.view));
        glUniformMatrix4fv(projMat_, 1, GL_FALSE, glm::value_ptr(cam.proj));
        for (const Object& object : scene.objects) {
            if (!object.mesh) continue;
            glUniformMatrix4fv(worldMat_, 1, GL_FALSE, glm::value_ptr(object.world));
            drawMesh(object);
        }
        cameras_[i] = cam;
        any_ = true;
    }
    glUseProgram(0);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previousFbo));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    checkGl("rendering the shadow maps");
}

void ShadowMaps::use(const PhongProgram& p) const {
    GLint casts[shading::kMaxLights] = {};
    glm::mat4 mats[shading::kMaxLights];
    for (glm::mat4& m : mats) m = glm::mat4(1.0f);
    for (std::size_t i = 0; i < cameras_.size() && i < std::size_t(shading::kMaxLights); ++i) {
        if (!cameras_[i]) continue;
        casts[i] = 1;
        mats[i] = cameras_[i]->shadowMat;
        glActiveTexture(GL_TEXTURE0 + kShadowMapUnit + GLuint(i));
        glBindTexture(GL_TEXTURE_2D, textures_[i]);
    }
    glActiveTexture(GL_TEXTURE0);
    glUniform1iv(p.lightShadow, shading::kMaxLights, casts);
    glUniformMatrix4fv(p.shadowMat, shading::kMaxLights, GL_FALSE, glm::value_ptr(mats[0]));
    checkGl("binding the shadow maps");
}

} // namespace phong::gl
