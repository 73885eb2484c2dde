// Shader compilation and program linking (see program.hpp). Logs are folded onto one line
// because every phong error message is one line.
#include "gl/program.hpp"

#include "gl/gl_error.hpp"
#include "gl/shader_variants.hpp"
#include "gl/shadow_pass.hpp"
#include "shading/light_block.hpp"

#include <phong/error.hpp>

#include <vector>

namespace phong::gl {

namespace {

std::string oneLine(std::string log) {
    while (!log.empty() && (log.back() == '\n' || log.back() == '\0' || log.back() == ' ')) log.pop_back();
    for (char& c : log)
        if (c == '\n' || c == '\r') c = ' ';
    return log.empty() ? "(no log)" : log;
}

std::string shaderLog(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::size_t(length > 0 ? length : 1), '\0');
    glGetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
    return oneLine(log.data());
}

std::string programLog(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::size_t(length > 0 ? length : 1), '\0');
    glGetProgramInfoLog(program, GLsizei(log.size()), nullptr, log.data());
    return oneLine(log.data());
}

GLuint compileShader(GLenum stage, const std::string& source, const std::string& what) {
    const char* stageName = stage == GL_VERTEX_SHADER ? "vertex shader" : "fragment shader";
    GLuint shader = glCreateShader(stage);
    if (shader == 0) throw backendError("gl: glCreateShader for " + what + " (" + stageName + ") failed");
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        std::string log = shaderLog(shader);
        glDeleteShader(shader);
        throw backendError("gl: compiling " + what + " (" + stageName + ") failed: " + log);
    }
    return shader;
}

} // namespace

Program::~Program() {
    if (name_) glDeleteProgram(name_);
}

Program& Program::operator=(Program&& other) noexcept {
    if (this != &other) {
        if (name_) glDeleteProgram(name_);
        name_ = other.name_;
        other.name_ = 0;
    }
    return *this;
}

Program compileProgram(const std::string& vertexSource, const std::string& fragmentSource, const std::string& what) {
    GLuint vs = compileShader(GL_VERTEX_SHADER, vertexSource, what);
    GLuint fs = 0;
    try {
        fs = compileShader(GL_FRAGMENT_SHADER, fragmentSource, what);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    Program program(glCreateProgram());
    glAttachShader(program.name(), vs);
    glAttachShader(program.name(), fs);
    glLinkProgram(program.name());
    // The program keeps what it linked; the shader objects are no longer needed.
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program.name(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) throw backendError("gl: linking " + what + " failed: " + programLog(program.name()));
    checkGl("compiling " + what);
    return program;
}

PhongProgram compilePhongProgram(const VariantKey& key) {
    std::string what = "phong program (" + variantName(key) + ")";
    PhongProgram p;
    p.program = compileProgram(shaderVariant("phong.vert", key), shaderVariant("phong.frag", key), what);
    const Program& prog = p.program;
    GLuint block = glGetUniformBlockIndex(prog.name(), "LightBlock");
    // Shading::None (or a scene without lights) reads no light, and a driver may then drop the block.
    if (block != GL_INVALID_INDEX) glUniformBlockBinding(prog.name(), block, kLightBlockBinding);
    glUseProgram(prog.name());
    // A sampler a mode does not read has location -1, which glUniform1i ignores.
    glUniform1i(prog.uniform("colorMap"), GLint(kColorMapUnit));
    glUniform1i(prog.uniform("specularMap"), GLint(kSpecularMapUnit));
    glUniform1i(prog.uniform("emissiveMap"), GLint(kEmissiveMapUnit));
    if (key.shadows) { // each light's map on its own unit: samplers of two types never share one
        GLint units[shading::kMaxLights];
        for (int i = 0; i < shading::kMaxLights; ++i) units[i] = GLint(kShadowMapUnit) + i;
        glUniform1iv(prog.uniform("shadowMap"), shading::kMaxLights, units);
        p.lightShadow = prog.uniform("lightShadow");
        p.shadowMat = prog.uniform("shadowMat");
    }
    glUseProgram(0);
    p.worldMat = prog.uniform("worldMat");
    p.viewMat = prog.uniform("viewMat");
    p.projMat = prog.uniform("projMat");
    p.normalMat = prog.uniform("normalMat");
    p.eyePos = prog.uniform("eyePos");
    p.matDiffuse = prog.uniform("matDiffuse");
    p.matSpecular = prog.uniform("matSpecular");
    p.matAmbient = prog.uniform("matAmbient");
    p.matEmissive = prog.uniform("matEmissive");
    p.matShininess = prog.uniform("matShininess");
    p.cameraNear = prog.uniform("cameraNear");
    p.cameraFar = prog.uniform("cameraFar");
    checkGl("binding the uniforms of " + what);
    return p;
}

PhongProgram compilePhongProgram(Shading shading, std::string_view aov) {
    VariantKey key;
    key.shading = shading;
    key.aov = std::string(aov);
    return compilePhongProgram(key);
}

} // namespace phong::gl
