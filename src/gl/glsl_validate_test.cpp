// The shaders as glslangValidator (Khronos' reference front end, Debian's glslang-tools)
// sees them: every stage in every shading mode, exactly as shader_variants.cpp assembles it,
// for the chapter's scene and for specialized variants; and VariantKey's defines and hash.
// A second compiler catches GLSL that llvmpipe happens to accept but the spec does not.
#include "gl/shader_variants.hpp"
#include "gl/shadow_pass.hpp"
#include "support/image_expect.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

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
    for (const char* aov :
         {"diffuse", "specular", "ambient", "emissive", "normal", "view", "reflect", "ndotl", "rdotv", "depth", "uv"}) {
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

// Specialized variants beyond the chapter's scene: every light type at once, none at all,
// Blinn, two-sided, every map, vertex colours, and no map — both stages, through glslangValidator.
TEST(GlslSpecializedVariant, EveryLightTypeMapAndOptionPassesGlslangValidator) {
    if (std::system("command -v glslangValidator > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "glslangValidator (Debian package glslang-tools) is not installed";
    VariantKey all;
    all.lightCount = 3;
    all.lightTypes = {LightType::Directional, LightType::Point, LightType::Spot};
    all.blinn = all.twoSided = all.specularMap = all.emissiveMap = all.vertexColours = true;
    VariantKey none;
    none.lightCount = 0;
    none.colorMap = false;
    std::filesystem::path dir = phong::testing::freshTempDir("glsl-specialized");
    int n = 0;
    for (VariantKey key : {all, none})
        for (Shading shading : {Shading::Fragment, Shading::Vertex, Shading::None, Shading::Flat})
            for (std::string aov : {"", "ndotl"})
                for (Variant v : {Variant{"phong.vert", "vert"}, Variant{"phong.frag", "frag"}}) {
                    key.shading = shading;
                    key.aov = aov;
                    std::filesystem::path source = dir / (std::to_string(++n) + "." + v.stage);
                    std::filesystem::path log = dir / (std::to_string(n) + ".log");
                    std::ofstream(source) << shaderVariant(v.file, key);
                    std::string command = std::string("glslangValidator -S ") + v.stage + " '" + source.string() +
                                          "' > '" + log.string() + "' 2>&1";
                    EXPECT_EQ(std::system(command.c_str()), 0) << variantName(key) << ":\n" << readAll(log);
                }
}

TEST(GlslSpecializedVariant, TheKeyBecomesDefinesAndEveryFieldChangesTheKey) {
    std::vector<Light> lights(2);
    lights[1].type = LightType::Spot;
    RenderOptions options;
    options.specular = SpecularModel::Blinn;
    VariantKey key = VariantKey::forFrame(lights, options, {});
    std::string defines = variantDefines(key);
    for (const char* line :
         {"#define PHONG_LIGHT_COUNT 2\n", "#define PHONG_LIGHT_TYPES kDirectional, kSpot,\n",
          "#define PHONG_LIGHTS PHONG_LIGHT(0) PHONG_LIGHT(1)\n", "#define PHONG_BLINN true\n",
          "#define PHONG_TWO_SIDED false\n", "#define PHONG_COLOR_MAP 1\n", "#define PHONG_SPECULAR_MAP 0\n"})
        EXPECT_NE(defines.find(line), std::string::npos) << line << " in\n" << defines;
    // A mesh without colours compiles the text it compiled before vertex colours existed.
    EXPECT_EQ(defines.find("PHONG_VERTEX_COLOURS"), std::string::npos) << defines;
    VariantKeyHash hash;
    std::vector<VariantKey> changed(8, key);
    changed[0].shading = Shading::Flat;
    changed[1].lightTypes[1] = LightType::Point;
    changed[2].lightCount = 1;
    changed[3].twoSided = true;
    changed[4].emissiveMap = true;
    changed[5].aov = "uv";
    changed[6].colorMap = false;
    changed[7].vertexColours = true;
    for (const VariantKey& other : changed) {
        EXPECT_FALSE(other == key) << variantName(other);
        EXPECT_NE(hash(other), hash(key)) << variantName(other);
    }
}

INSTANTIATE_TEST_SUITE_P(EveryShadingMode, GlslVariant,
                         ::testing::Values(Shading::Fragment, Shading::Vertex, Shading::None, Shading::Flat),
                         [](const auto& param) { return std::string(shadingDefine(param.param).substr(14)); });

} // namespace
} // namespace phong::gl
