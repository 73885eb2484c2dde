// Mesh upload (see mesh_buffers.hpp). Vertices are interleaved floats: position, normal,
// uv and, for flat meshes, the triangle's world-space normal; vertex colours in a buffer apart.
#include "gl/mesh_buffers.hpp"

#include "gl/gl_error.hpp"
#include "shading/faces.hpp"
#include "shading/phong.hpp"

#include <phong/error.hpp>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace phong::gl {

namespace {

// Checks the mesh and returns the normals to upload: its own, or smooth ones if it has none.
std::vector<glm::vec3> checkedNormals(const Mesh& mesh) {
    shading::hasVertexColours(mesh, "gl"); // one colour per position, or none
    std::string what = "gl: mesh '" + mesh.name + "': ";
    if (mesh.indices.size() % 3 != 0)
        throw backendError(what + std::to_string(mesh.indices.size()) + " indices is not a whole number of triangles");
    for (std::uint32_t i : mesh.indices)
        if (i >= mesh.positions.size())
            throw backendError(what + "index " + std::to_string(i) + " is out of range (" +
                               std::to_string(mesh.positions.size()) + " positions)");
    if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
        throw backendError(what + std::to_string(mesh.uvs.size()) + " uvs for " +
                           std::to_string(mesh.positions.size()) + " positions");
    if (mesh.normals.size() == mesh.positions.size()) return mesh.normals;
    if (!mesh.normals.empty())
        throw backendError(what + std::to_string(mesh.normals.size()) + " normals for " +
                           std::to_string(mesh.positions.size()) + " positions");
    Mesh smooth = mesh;
    computeSmoothNormals(smooth);
    return std::move(smooth.normals);
}

void append(std::vector<float>& out, glm::vec3 v) { out.insert(out.end(), {v.x, v.y, v.z}); }
void append(std::vector<float>& out, glm::vec2 v) { out.insert(out.end(), {v.x, v.y}); }

constexpr GLuint kColourLocation = 4; // phong.vert's a_colour

// Vertex attribute pointers for `floats` floats per vertex: 3 + 3 + 2 (+ 3 when flat).
void describeVertices(GLsizei floats) {
    const GLsizei stride = floats * GLsizei(sizeof(float));
    const int sizes[] = {3, 3, 2, 3};
    std::size_t offset = 0;
    for (GLuint location = 0; location < 4 && offset < std::size_t(floats); ++location) {
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(location, sizes[location], GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<const void*>(offset * sizeof(float)));
        offset += std::size_t(sizes[location]);
    }
}

} // namespace

GpuMesh::~GpuMesh() { release(); }

GpuMesh::GpuMesh(GpuMesh&& other) noexcept
    : vao_(std::exchange(other.vao_, 0)), vertices_(std::exchange(other.vertices_, 0)),
      indices_(std::exchange(other.indices_, 0)), colours_(std::exchange(other.colours_, 0)),
      count_(std::exchange(other.count_, 0)) {}

GpuMesh& GpuMesh::operator=(GpuMesh&& other) noexcept {
    if (this != &other) {
        release();
        vao_ = std::exchange(other.vao_, 0);
        vertices_ = std::exchange(other.vertices_, 0);
        indices_ = std::exchange(other.indices_, 0);
        colours_ = std::exchange(other.colours_, 0);
        count_ = std::exchange(other.count_, 0);
    }
    return *this;
}

void GpuMesh::release() {
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (vertices_) glDeleteBuffers(1, &vertices_);
    if (indices_) glDeleteBuffers(1, &indices_);
    if (colours_) glDeleteBuffers(1, &colours_);
    vao_ = vertices_ = indices_ = colours_ = 0;
    count_ = 0;
}

GpuMesh::GpuMesh(std::span<const float> vertices, GLsizei floatsPerVertex, std::span<const std::uint32_t> indices,
                 std::span<const glm::vec3> colours) {
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(1, &vertices_);
    glBindBuffer(GL_ARRAY_BUFFER, vertices_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size_bytes()), vertices.data(), GL_STATIC_DRAW);
    describeVertices(floatsPerVertex);
    if (!colours.empty()) {
        glGenBuffers(1, &colours_);
        glBindBuffer(GL_ARRAY_BUFFER, colours_);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(colours.size_bytes()), colours.data(), GL_STATIC_DRAW);
        glEnableVertexAttribArray(kColourLocation);
        glVertexAttribPointer(kColourLocation, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    }
    count_ = GLsizei(vertices.size() / std::size_t(floatsPerVertex));
    if (!indices.empty()) {
        glGenBuffers(1, &indices_);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_); // recorded in the VAO
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size_bytes()), indices.data(), GL_STATIC_DRAW);
        count_ = GLsizei(indices.size());
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void GpuMesh::draw() const {
    if (count_ == 0) return;
    glBindVertexArray(vao_);
    if (indices_)
        glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
    else
        glDrawArrays(GL_TRIANGLES, 0, count_);
    glBindVertexArray(0);
}

GpuMesh uploadIndexed(const Mesh& mesh) {
    std::vector<glm::vec3> normals = checkedNormals(mesh);
    if (mesh.indices.empty()) return {}; // no triangles: the constructor would draw vertices in order
    std::vector<float> vertices;
    vertices.reserve(mesh.positions.size() * 8);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        append(vertices, mesh.positions[i]);
        append(vertices, normals[i]);
        append(vertices, mesh.uvs.empty() ? glm::vec2(0.0f) : mesh.uvs[i]);
    }
    GpuMesh out(vertices, 8, mesh.indices, mesh.colours);
    checkGl("uploading mesh '" + mesh.name + "'");
    return out;
}

GpuMesh uploadFlat(const Mesh& mesh, const glm::mat4& world) {
    std::vector<glm::vec3> normals = checkedNormals(mesh);
    std::vector<float> vertices;
    std::vector<glm::vec3> colours; // per corner, as the vertices are
    vertices.reserve(mesh.indices.size() * 11);
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t* corner = &mesh.indices[t];
        glm::vec3 w[3];
        for (int k = 0; k < 3; ++k) w[k] = glm::vec3(world * glm::vec4(mesh.positions[corner[k]], 1.0f));
        glm::vec3 flat = shading::flatNormal(w[0], w[1], w[2]);
        for (int k = 0; k < 3; ++k) {
            append(vertices, mesh.positions[corner[k]]);
            append(vertices, normals[corner[k]]);
            append(vertices, mesh.uvs.empty() ? glm::vec2(0.0f) : mesh.uvs[corner[k]]);
            append(vertices, flat);
            if (mesh.hasColours()) colours.push_back(mesh.colours[corner[k]]);
        }
    }
    GpuMesh out(vertices, 11, {}, colours);
    checkGl("uploading flat mesh '" + mesh.name + "'");
    return out;
}

} // namespace phong::gl
