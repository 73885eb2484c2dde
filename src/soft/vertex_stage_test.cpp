// The vertex stage's two builds — 8 vertices at a time with AVX2 + FMA, one at a time in
// scalar float — must write the same gl_Position, window coordinates, clip masks and
// varyings, bit for bit, whatever the vertices (NaN, huge, behind the eye) and matrices.
#include "scene/assets.hpp"
#include "soft/fragment_stage.hpp"
#include "soft/vertex_stage.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>

namespace phong::soft {
namespace {

struct ForceScalar {
    ForceScalar() { forceSse2ForTesting(true); }
    ~ForceScalar() { forceSse2ForTesting(false); }
};

Mesh randomMesh(std::mt19937& rng, int vertices) {
    std::uniform_real_distribution<float> coord(-30.0f, 30.0f), unit(-1.0f, 1.0f), pick(0.0f, 1.0f);
    Mesh m;
    for (int i = 0; i < vertices; ++i) {
        glm::vec3 p(coord(rng), coord(rng), coord(rng));
        const float odd = pick(rng);
        if (odd < 0.01f)
            p.x = std::numeric_limits<float>::quiet_NaN();
        else if (odd < 0.02f)
            p.y = 1e30f;
        else if (odd < 0.03f)
            p.z = -std::numeric_limits<float>::infinity();
        m.positions.push_back(p);
        m.normals.push_back(glm::vec3(unit(rng), unit(rng), unit(rng)));
        m.uvs.push_back(glm::vec2(unit(rng), unit(rng)));
    }
    return m;
}

TEST(VertexStageAvx2, EightAtOnceWritesExactlyWhatTheScalarLoopWrites) {
    if (!avx2Available()) GTEST_SKIP() << "this CPU has no AVX2 + FMA: only the scalar loop runs";
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> angle(0.0f, 6.28f), scale(0.2f, 3.0f);
    for (int round = 0; round < 6; ++round) {
        Object object;
        object.mesh = std::make_shared<Mesh>(randomMesh(rng, 1003)); // not a multiple of 8: the tail is scalar
        object.world = glm::scale(glm::rotate(glm::mat4(1.0f), angle(rng), glm::vec3(0.3f, 1.0f, -0.2f)),
                                  glm::vec3(scale(rng), scale(rng), scale(rng)));
        Scene scene;
        scene.camera.eye = glm::vec3(10.0f * float(round) - 20.0f, 12.0f, 25.0f);
        RenderOptions options;
        options.width = 640 + round, options.height = 480 - round;
        options.shading = round % 2 ? Shading::Flat : Shading::Fragment;
        const VertexUniforms u = vertexUniforms(object, scene, options);
        VertexBuffer simd, scalar;
        for (VertexBuffer* b : {&simd, &scalar}) {
            b->stride = varyingStride(options.shading, false);
            b->resize(object.mesh->positions.size());
        }
        runVertexStage(*object.mesh, u, 0, object.mesh->positions.size(), simd);
        {
            ForceScalar force;
            runVertexStage(*object.mesh, u, 0, object.mesh->positions.size(), scalar);
        }
        for (std::size_t i = 0; i < simd.size(); ++i) {
            const VertexPosition &a = simd.positions[i], &b = scalar.positions[i];
            ASSERT_EQ(std::memcmp(&a.clip, &b.clip, sizeof a.clip), 0) << "round " << round << " vertex " << i;
            ASSERT_EQ(std::memcmp(&a.window, &b.window, sizeof a.window), 0) << "round " << round << " vertex " << i;
            ASSERT_EQ(a.clipMask, b.clipMask) << "round " << round << " vertex " << i;
            ASSERT_EQ(std::memcmp(simd.varyingsOf(i), scalar.varyingsOf(i), sizeof(float) * std::size_t(simd.stride)),
                      0)
                << "round " << round << " vertex " << i;
        }
    }
}

// The vector loop's stores: a range of whole groups of 8 in the middle of the buffer, varyings
// 14 floats apart (as with v_colour, which writeColours fills): nothing outside the range nor
// past each vertex's 11 varyings changes, and a mesh without uvs gets (0, 0).
TEST(VertexStageAvx2, WritesOnlyItsOwnVerticesAndVaryings) {
    if (!avx2Available()) GTEST_SKIP() << "this CPU has no AVX2 + FMA: only the scalar loop runs";
    std::mt19937 rng(5);
    for (bool uvs : {true, false}) {
        Object object;
        Mesh mesh = randomMesh(rng, 96);
        if (!uvs) mesh.uvs.clear();
        object.mesh = std::make_shared<Mesh>(mesh);
        Scene scene;
        RenderOptions options;
        const VertexUniforms u = vertexUniforms(object, scene, options);
        VertexBuffer simd, scalar;
        for (VertexBuffer* b : {&simd, &scalar}) {
            b->stride = 14;
            b->resize(mesh.positions.size());
            std::memset(static_cast<void*>(b->positions.data()), 0x5A, b->positions.size() * sizeof(VertexPosition));
            std::memset(b->varyings.data(), 0x5A, b->varyings.size() * sizeof(float));
        }
        const std::size_t begin = 16, end = 16 + 8 * 7;
        runVertexStage(mesh, u, begin, end, simd);
        {
            ForceScalar force;
            runVertexStage(mesh, u, begin, end, scalar);
        }
        EXPECT_EQ(std::memcmp(simd.positions.data(), scalar.positions.data(), simd.positions.size() * sizeof(VertexPosition)), 0) << uvs;
        EXPECT_EQ(std::memcmp(simd.varyings.data(), scalar.varyings.data(), simd.varyings.size() * sizeof(float)), 0) << uvs;
        std::uint32_t sentinel;
        std::memset(&sentinel, 0x5A, sizeof sentinel);
        for (std::size_t i = 0; i < simd.size(); ++i) {
            const bool inside = i >= begin && i < end;
            std::uint32_t mask = simd.positions[i].clipMask;
            EXPECT_EQ(mask == sentinel, !inside) << "vertex " << i;
            const float* v = simd.varyingsOf(i);
            for (int k = 0; k < 14; ++k) {
                std::uint32_t bits;
                std::memcpy(&bits, v + k, 4);
                EXPECT_EQ(bits == sentinel, !inside || k >= 11) << "vertex " << i << " varying " << k;
            }
            if (inside && !uvs) {
                EXPECT_EQ(v[varying::uv], 0.0f);
                EXPECT_EQ(v[varying::uv + 1], 0.0f);
            }
        }
    }
}

} // namespace
} // namespace phong::soft
