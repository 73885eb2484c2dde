// Mesh helpers: consumes a mesh's positions and triangles; produces its axis-aligned bounds
// and, for meshes that come without normals, area-weighted smooth vertex normals (DESIGN §2).
#include <phong/mesh.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <vector>

namespace phong {

Bounds bounds(const Mesh& mesh) {
    if (mesh.positions.empty()) return {};
    Bounds b{mesh.positions.front(), mesh.positions.front()};
    for (const glm::vec3& p : mesh.positions) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

// Precondition: every index names a position (the loaders check this before calling).
void computeSmoothNormals(Mesh& mesh) {
    std::vector<glm::vec3> sum(mesh.positions.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        const glm::vec3 p0 = mesh.positions[i0];
        // Unnormalized: its length is twice the triangle's area, which is the weight.
        const glm::vec3 face = glm::cross(mesh.positions[i1] - p0, mesh.positions[i2] - p0);
        sum[i0] += face;
        sum[i1] += face;
        sum[i2] += face;
    }
    mesh.normals.resize(mesh.positions.size());
    for (std::size_t i = 0; i < sum.size(); ++i) {
        const float length = glm::length(sum[i]);
        // No face, or faces that cancel: any unit vector beats a zero that shading would divide by.
        mesh.normals[i] = (length > 0.0f && std::isfinite(length)) ? sum[i] / length : glm::vec3(0.0f, 1.0f, 0.0f);
    }
}

} // namespace phong
