// The shaders as glslangValidator (Khronos' reference front end, Debian's glslang-tools)
// sees them: every stage in every shading mode, exactly as shader_variants.cpp assembles it.
// A second compiler catches GLSL that llvmpipe happens to accept but the spec does not.
#include "gl/shader_variants.hpp"
#include "gl/shadow_pass.hpp"
#include "support/image_expect.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace phong::gl {
namespace {

struct Variant {
    const char* file;  // shaders/FILE
    const char* stage; // glslangValidator -S
};

std::string readAll(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

class GlslVariant : public ::testing::TestWithParam<Shading> {};

TEST_P(GlslVariant, BothStagesPassGlslangValidator) {
    if (std::system("command -v glslangValidator > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "glslangValidator (Debian package glslang-tools) is not installed";
    std::string mode(shadingDefine(GetParam()));
    std::filesystem::path dir = phong::testing::freshTempDir("glsl-" + mode);
    for (Variant v : {Variant{"phong.vert", "vert"}, Variant{"phong.frag", "frag"}}) {
        std::filesystem::path source = dir / (mode + "." + v.stage);
        std::filesystem::path log = dir / (mode + "." + v.stage + ".log");
        std::ofstream(source) << shaderVariant(v.file, GetParam());
        std::string command =
            std::string("glslangValidator -S ") + v.stage + " '" + source.string() + "' > '" + log.string() + "' 2>&1";
        EXPECT_EQ(std::system(command.c_str()), 0) << v.file << " with " << mode << ":\n" << readAll(log);
    }
}

// The per-term variants of `render --aov`: src/soft/aov.hpp's terms, in every mode.
TEST_P(GlslVariant, EveryPerTermFragmentShaderPassesGlslangValidator) {
    if (std::system("command -v glslangValidator > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "glslangValidator (Debian package glslang-tools) is not installed";
    std::string mode(shadingDefine(GetParam()));
    std::filesystem::path dir = phong::testing::freshTempDir("glsl-aov-" + mode);
    for (const char* aov : {"diffuse", "specular", "ambient", "emissive", "normal", "view", "reflect", "ndotl", "rdotv",
                            "depth", "uv"}) {
        std::filesystem::path source = dir / (std::string(aov) + ".frag");
        std::filesystem::path log = dir / (std::string(aov) + ".log");
        std::string text = shaderVariant("phong.frag", GetParam(), aov);
        EXPECT_NE(text.find("#define " + aovDefine(aov) + " 1\n"), std::string::npos) << aov;
        std::ofstream(source) << text;
        std::string command = "glslangValidator -S frag '" + source.string() + "' > '" + log.string() + "' 2>&1";
        EXPECT_EQ(std::system(command.c_str()), 0) << aov << " with " << mode << ":\n" << readAll(log);
    }
}

// Issue 17: the shadow programs' fragment shader (PHONG_SHADOWS), colour and `shadow` term.
TEST_P(GlslVariant, ShadowFragmentShadersPassGlslangValidator) {
    if (std::system("command -v glslangValidator > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "glslangValidator (Debian package glslang-tools) is not installed";
    std::string mode(shadingDefine(GetParam()));
    std::filesystem::path dir = phong::testing::freshTempDir("glsl-shadows-" + mode);
    for (const char* aov : {"", "shadow"}) {
        std::filesystem::path source = dir / (std::string(aov) + "shadows.frag");
        std::filesystem::path log = dir / (std::string(aov) + "shadows.log");
        std::string text = withDefine(shaderVariant("phong.frag", GetParam(), aov), "PHONG_SHADOWS");
        std::ofstream(source) << text;
        std::string command = "glslangValidator -S frag '" + source.string() + "' > '" + log.string() + "' 2>&1";
        EXPECT_EQ(std::system(command.c_str()), 0) << aov << " with " << mode << ":\n" << readAll(log);
    }
}

TEST_P(GlslVariant, DefinesTheModeRightAfterVersionAndExpandsIncludes) {
    for (const char* file : {"phong.vert", "phong.frag"}) {
        std::string text = shaderVariant(file, GetParam());
        std::string expectedStart = "#version 300 es\n#define " + std::string(shadingDefine(GetParam())) + " 1\n";
        EXPECT_EQ(text.rfind(expectedStart, 0), 0u) << file;
        EXPECT_EQ(text.find("\n#include"), std::string::npos) << file;
        EXPECT_NE(text.find("Terms phongTerms("), std::string::npos) << file << " lacks phong_lighting.glsl";
    }
}

INSTANTIATE_TEST_SUITE_P(EveryShadingMode, GlslVariant,
                         ::testing::Values(Shading::Fragment, Shading::Vertex, Shading::None, Shading::Flat),
                         [](const auto& param) { return std::string(shadingDefine(param.param).substr(14)); });

} // namespace
} // namespace phong::gl
