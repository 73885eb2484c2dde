// Vertex and index buffers: consumes a phong::Mesh (object space); produces a vertex array
// object that draws it with the attribute locations of shaders/phong.vert (0 a_position,
// 1 a_normal, 2 a_texCoord, 3 a_flatNormal, 4 a_colour where the mesh has vertex colours).
#pragma once

#include <phong/mesh.hpp>

#include <GLES3/gl3.h>
#include <glm/glm.hpp>

#include <cstdint>
#include <span>

namespace phong::gl {

// Owns a VAO and its buffers; the context that made them must be current when it dies.
class GpuMesh {
  public:
    GpuMesh() = default;
    // Uploads interleaved vertices (`floatsPerVertex` = 8, or 11 with a_flatNormal) and, if
    // `indices` is not empty, a GL_UNSIGNED_INT index buffer; else the vertices are drawn in order.
    // `colours`, one per vertex or empty, go in a buffer of their own (a_colour): a mesh without
    // them is uploaded exactly as before.
    GpuMesh(std::span<const float> vertices, GLsizei floatsPerVertex, std::span<const std::uint32_t> indices,
            std::span<const glm::vec3> colours = {});
    ~GpuMesh();
    GpuMesh(GpuMesh&& other) noexcept;
    GpuMesh& operator=(GpuMesh&& other) noexcept;
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    // glDrawElements with 32-bit indices for an indexed mesh, glDrawArrays for a flat one.
    void draw() const;

  private:
    void release();

    GLuint vao_ = 0;
    GLuint vertices_ = 0;
    GLuint indices_ = 0; // 0 for a de-indexed (flat) mesh
    GLuint colours_ = 0; // 0 without vertex colours
    GLsizei count_ = 0;  // indices, or vertices when de-indexed
};

// The mesh as it is: one vertex per position, its indices as GL_UNSIGNED_INT. A mesh
// without normals gets computeSmoothNormals'; without uvs, (0,0). Throws backendError on an
// index out of range or attribute arrays of the wrong length.
GpuMesh uploadIndexed(const Mesh& mesh);

// Shading::Flat: three vertices per triangle, each carrying the triangle's world-space
// geometric normal phong::shading::flatNormal of the world-transformed corners.
GpuMesh uploadFlat(const Mesh& mesh, const glm::mat4& world);

} // namespace phong::gl
