// GLSL programs: consumes vertex and fragment shader sources; produces a linked program
// object, or a backendError that carries the compiler's or linker's log on one line.
#pragma once

#include "gl/shader_variants.hpp"

#include <phong/renderer.hpp>

#include <GLES3/gl3.h>

#include <string>
#include <string_view>

namespace phong::gl {

// Owns one linked program object; the context that made it must be current when it dies.
class Program {
  public:
    Program() = default;
    explicit Program(GLuint name) : name_(name) {}
    ~Program();
    Program(Program&& other) noexcept : name_(other.name_) { other.name_ = 0; }
    Program& operator=(Program&& other) noexcept;
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;

    GLuint name() const { return name_; }
    GLint uniform(const char* uniformName) const { return glGetUniformLocation(name_, uniformName); }

  private:
    GLuint name_ = 0;
};

// Compiles and links; `what` names the program in messages ("phong, fragment shading").
// Throws backendError("gl: compiling WHAT (fragment shader) failed: <log>").
Program compileProgram(const std::string& vertexSource, const std::string& fragmentSource, const std::string& what);

// The phong program of shaders/phong.vert + phong.frag for one VariantKey, with its
// LightBlock bound to uniform buffer binding kLightBlockBinding, its maps to the texture units
// below, and the locations of its uniforms (-1 where a variant does not use one).
inline constexpr GLuint kLightBlockBinding = 0;
inline constexpr GLuint kColorMapUnit = 0;    // md
inline constexpr GLuint kSpecularMapUnit = 1; // ms (Fragment and Flat shading, where the object has the map)
inline constexpr GLuint kEmissiveMapUnit = 2; // me (likewise)

struct PhongProgram {
    Program program;
    GLint worldMat = -1, viewMat = -1, projMat = -1, normalMat = -1, eyePos = -1;
    GLint matDiffuse = -1, matSpecular = -1, matAmbient = -1, matEmissive = -1, matShininess = -1;
    GLint cameraNear = -1, cameraFar = -1; // per-term images only
    GLint lightShadow = -1, shadowMat = -1; // PHONG_SHADOWS programs only (shadow_pass.hpp)
};

PhongProgram compilePhongProgram(const VariantKey& key);
// The chapter's scene (VariantKey's defaults) in `shading`; `aov` not empty: the variant that
// writes that term instead of the colour.
PhongProgram compilePhongProgram(Shading shading, std::string_view aov = {});

} // namespace phong::gl
