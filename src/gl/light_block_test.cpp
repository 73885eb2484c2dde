// src/shading/light_block.hpp's std140 mirror against the layout the driver computes for
// shaders/phong_lighting.glsl's LightBlock: every member's GL_UNIFORM_OFFSET and the
// block's GL_UNIFORM_BLOCK_DATA_SIZE, in each program that reads the lights.
#include "gl/egl_platform.hpp"
#include "gl/program.hpp"
#include "gl/shader_variants.hpp"
#include "shading/light_block.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

namespace phong::gl {
namespace {

using shading::LightBlockStd140;
using shading::LightStd140;

struct Member {
    const char* name;
    std::size_t offset;
};

const Member kLightMembers[] = {
    {"direction", offsetof(LightStd140, direction)},
    {"type", offsetof(LightStd140, type)},
    {"position", offsetof(LightStd140, position)},
    {"cosInner", offsetof(LightStd140, cosInner)},
    {"sd", offsetof(LightStd140, sd)},
    {"cosOuter", offsetof(LightStd140, cosOuter)},
    {"ss", offsetof(LightStd140, ss)},
    {"sa", offsetof(LightStd140, sa)},
    {"attenuation", offsetof(LightStd140, attenuation)},
    {"spotDirection", offsetof(LightStd140, spotDirection)},
};

// GL's offset of the block member `name`, or -1 if the program has no such active uniform.
GLint glOffset(GLuint program, const std::string& name) {
    const char* names[] = {name.c_str()};
    GLuint index = GL_INVALID_INDEX;
    glGetUniformIndices(program, 1, names, &index);
    if (index == GL_INVALID_INDEX) return -1;
    GLint offset = -1;
    glGetActiveUniformsiv(program, 1, &index, GL_UNIFORM_OFFSET, &offset);
    return offset;
}

class LightBlockLayout : public ::testing::TestWithParam<Shading> {};

TEST_P(LightBlockLayout, EveryOffsetAndTheSizeMatchWhatGlReports) {
    EglPlatform platform;
    platform.makeCurrent();
    PhongProgram p = compilePhongProgram(GetParam());
    GLuint program = p.program.name();
    GLuint block = glGetUniformBlockIndex(program, "LightBlock");
    ASSERT_NE(block, GL_INVALID_INDEX);
    GLint size = 0;
    glGetActiveUniformBlockiv(program, block, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    EXPECT_EQ(std::size_t(size), sizeof(LightBlockStd140));
    EXPECT_EQ(glOffset(program, "lightCount"), GLint(offsetof(LightBlockStd140, lightCount)));
    for (int i = 0; i < shading::kMaxLights; ++i) {
        for (const Member& m : kLightMembers) {
            std::string name = "lights[" + std::to_string(i) + "]." + m.name;
            std::size_t expected = offsetof(LightBlockStd140, lights) + std::size_t(i) * sizeof(LightStd140) + m.offset;
            EXPECT_EQ(glOffset(program, name), GLint(expected)) << name;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(ProgramsThatReadTheLights, LightBlockLayout,
                         ::testing::Values(Shading::Fragment, Shading::Vertex, Shading::Flat),
                         [](const auto& param) { return std::string(shadingDefine(param.param).substr(14)); });

} // namespace
} // namespace phong::gl
