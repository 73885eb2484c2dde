// The simple built-in meshes: consumes a size (and, for the sphere, a tessellation); produces
// a uv sphere, a cube and a ground plane with unit normals, uvs, and counter-clockwise
// winding seen from outside (OpenGL's front face).
#include <phong/error.hpp>
#include <phong/mesh.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <array>
#include <cmath>
#include <string>

namespace phong {
namespace {

// One square face: centre c, `right` and `up` half-edge vectors with cross(right, up) along
// the outward normal, so that (−,−) (+,−) (+,+) (−,+) is counter-clockwise from outside.
// uv (0,0) is the top-left corner as the face is seen from outside (t = 0 is the top row).
void appendQuad(Mesh& mesh, glm::vec3 c, glm::vec3 right, glm::vec3 up) {
    const auto first = std::uint32_t(mesh.positions.size());
    const glm::vec3 n = glm::normalize(glm::cross(right, up));
    constexpr std::array<glm::vec2, 4> corners{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
    for (glm::vec2 k : corners) {
        mesh.positions.push_back(c + k.x * right + k.y * up);
        mesh.normals.push_back(n);
        mesh.uvs.emplace_back((k.x + 1.0f) * 0.5f, (1.0f - k.y) * 0.5f);
    }
    mesh.indices.insert(mesh.indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
}

void requirePositive(float value, const char* what) {
    if (!(value > 0.0f) || !std::isfinite(value))
        throw usageError(std::string(what) + ": must be a finite number > 0, got " + std::to_string(value));
}

} // namespace

Mesh makeSphere(float radius, int rings, int segments) {
    requirePositive(radius, "sphere radius");
    if (rings < 2 || segments < 3 || rings > 4096 || segments > 8192)
        throw usageError("sphere tessellation: rings must be 2..4096 and segments 3..8192");
    Mesh mesh;
    mesh.name = "builtin:sphere";
    // Column `segments` repeats column 0 at u = 1, so that uvs never wrap back across a triangle.
    for (int ring = 0; ring <= rings; ++ring) {
        const float theta = glm::pi<float>() * float(ring) / float(rings); // 0 at the north pole (+y)
        for (int seg = 0; seg <= segments; ++seg) {
            const float phi = glm::two_pi<float>() * float(seg) / float(segments);
            // u grows from +x toward −z: left to right as seen from outside, so the map is not mirrored.
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            mesh.positions.push_back(radius * n);
            mesh.normals.push_back(n);
            mesh.uvs.emplace_back(float(seg) / float(segments), float(ring) / float(rings));
        }
    }
    const auto stride = std::uint32_t(segments + 1);
    for (std::uint32_t ring = 0; ring < std::uint32_t(rings); ++ring) {
        for (std::uint32_t seg = 0; seg < std::uint32_t(segments); ++seg) {
            const std::uint32_t a = ring * stride + seg; // (ring, seg)
            const std::uint32_t b = a + stride;          // one ring south
            const std::uint32_t c = b + 1;               // south and east
            const std::uint32_t d = a + 1;               // east
            // At a pole two corners of the quad are the pole itself: keep only the real triangle.
            if (ring + 1 < std::uint32_t(rings)) mesh.indices.insert(mesh.indices.end(), {a, b, c});
            if (ring > 0) mesh.indices.insert(mesh.indices.end(), {a, c, d});
        }
    }
    return mesh;
}

Mesh makeCube(float half) {
    requirePositive(half, "cube half size");
    Mesh mesh;
    mesh.name = "builtin:cube";
    const glm::vec3 x(half, 0, 0), y(0, half, 0), z(0, 0, half);
    appendQuad(mesh, x, -z, y);  // +x
    appendQuad(mesh, -x, z, y);  // −x
    appendQuad(mesh, y, x, -z);  // +y: the top, its first row toward −z
    appendQuad(mesh, -y, x, z);  // −y
    appendQuad(mesh, z, x, y);   // +z
    appendQuad(mesh, -z, -x, y); // −z
    return mesh;
}

Mesh makePlane(float half) {
    requirePositive(half, "plane half size");
    Mesh mesh;
    mesh.name = "builtin:plane";
    appendQuad(mesh, glm::vec3(0.0f), glm::vec3(half, 0, 0), glm::vec3(0, 0, -half)); // seen from +y
    return mesh;
}

} // namespace phong
