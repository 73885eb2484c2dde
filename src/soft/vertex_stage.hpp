// Vertex stage: the chapter's vertex shader (shaders/phong.vert) in C++, then draw's
// post-vertex-shader step (clip mask, perspective divide, viewport).
//
// Consumes: one object's mesh (object-space positions, normals, uvs, colours), its world matrix, the
//           camera's viewMat and projMat, and — for Shading::Vertex — the lights and material.
// Produces: a VertexBuffer: gl_Position, window coordinates, the clip mask and the varyings
//           (v_worldPos, v_normal, v_view, v_texCoord, v_colour and, for vertex lighting, v_d, v_s).
#pragma once

#include "soft/pipeline.hpp"

#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <span>

namespace phong::soft {

// The uniforms of phong.vert, plus what the viewport transform needs.
struct VertexUniforms {
    glm::mat4 worldMat{1.0f};
    glm::mat4 viewMat{1.0f};
    glm::mat4 projMat{1.0f};
    glm::mat3 normalMat{1.0f}; // transpose(inverse(mat3(worldMat)))
    glm::vec3 eyePos{0.0f};
    int width = 1, height = 1;
    Shading shading = Shading::Fragment;
    bool twoSided = false;               // --two-sided, or the material is doubleSided (shading/faces.hpp)
    bool colours = false;                // the mesh's vertex colours multiply md (v_colour, or v_d in Vertex)
    bool blinn = false;                  // Shading::Vertex: SpecularModel::Blinn
    const Material* material = nullptr;  // Shading::Vertex
    std::span<const Light> lights;       // Shading::Vertex
};

VertexUniforms vertexUniforms(const Object& object, const Scene& scene, const RenderOptions& options);

// Floats per vertex the fragment stage will read for this shading.
int varyingStride(Shading shading, bool twoSided);
// The same for an object's uniforms: v_colour's 3 floats on top where it has vertex colours.
int varyingStride(const VertexUniforms& u);

// Runs the vertex shader on vertices [begin, end) of `mesh` into `out` (already sized).
void runVertexStage(const Mesh& mesh, const VertexUniforms& u, std::size_t begin, std::size_t end, VertexBuffer& out);

// The same for the whole groups of 8 in [begin, end) with AVX2 + FMA, bit-identical
// (vertex_stage_avx2.cpp): not for Shading::Vertex; call only where avx2Available().
void runVertexStageAvx2(const Mesh& mesh, const VertexUniforms& u, std::size_t begin, std::size_t end, VertexBuffer& out);

// draw's clip test (draw_cliptest_tmp.h): bit i set when the vertex is outside plane i, and
// kNonFinite (pipeline.hpp) when a coordinate is NaN or infinite.
std::uint32_t clipMask(glm::vec4 clip);

// Perspective divide and viewport transform of a vertex that needs no clipping, as draw_llvm.c's
// generate_viewport does it: 1/w by division, then x·(1/w)·scale + translate as one fused
// multiply-add (llvm.fmuladd, fused on hosts with FMA). z_w = z_ndc·0.5 + 0.5.
glm::vec4 viewportTransform(glm::vec4 clip, int width, int height);

// The same for a vertex the clipper made (draw_pipe_clip.c: interp), which is plain C: no fusing.
glm::vec4 viewportTransformUnfused(glm::vec4 clip, int width, int height);

} // namespace phong::soft
