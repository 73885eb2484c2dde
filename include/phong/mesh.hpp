// Mesh: an indexed triangle list, the vertex attributes the chapter's vertex shader reads.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace phong {

struct Mesh {
    std::vector<glm::vec3> positions;  // object space
    std::vector<glm::vec3> normals;    // object space, unit length, one per position
    // One per position (or empty). Internal convention: t = 0 is the texture's first row, which
    // is the image's top row (images are stored top row first, and the gl back end uploads
    // them as they are). glTF's uvs are already this; the OBJ loader stores (u, 1 − v).
    std::vector<glm::vec2> uvs;
    // One per position (or empty): the vertex colour, linear RGB ≥ 0, one more factor of md
    // (md = colour-map texel × material diffuse × vertex colour). glTF COLOR_0, OBJ
    // `v x y z r g b`, PLY red green blue. Empty: no factor (white), as before.
    std::vector<glm::vec3> colours;
    std::vector<std::uint32_t> indices; // three per triangle, counter-clockwise = front
    std::string name;

    std::size_t triangleCount() const { return indices.size() / 3; }
    bool hasColours() const { return !colours.empty(); }
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 centre() const { return (min + max) * 0.5f; }
};

Bounds bounds(const Mesh& mesh);

// Area-weighted smooth normals (the cross product of two edges weights each face by its area).
// A vertex no face touches, or whose faces cancel, gets (0,1,0) so that no normal is zero.
void computeSmoothNormals(Mesh& mesh);

// The built-in meshes of DESIGN.md §3. `level` is the tessellation level (segments per patch
// side for the teapot, rings for the sphere).
Mesh makeTeapot(int level = 16);   // Newell's 32 patches, ×5, centred on its bounding box
Mesh makeSphere(float radius = 12.0f, int rings = 64, int segments = 128);
Mesh makeCube(float half = 10.0f);
Mesh makePlane(float half = 20.0f); // y = 0, normal +y

} // namespace phong
