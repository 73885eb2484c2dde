// Tests of loadObj on well-formed files: index forms, negative indices, triangulation,
// de-duplication, uv flip, smooth normals for missing vn, objects per material, line syntax.

#include "scene/assets.hpp"
#include "scene/obj_test_files.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace phong {
namespace {

using testing::writeFiles;

std::vector<Object> loadOne(const std::string& folder, const std::string& obj) {
    return loadObj((writeFiles(folder, {{"m.obj", obj}}) / "m.obj").string());
}

Mesh onlyMesh(const std::vector<Object>& objects) { // a copy: callers pass a temporary
    EXPECT_EQ(objects.size(), 1u);
    return *objects.at(0).mesh;
}

constexpr const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
constexpr const char* kUvsAndNormals = "vt 0.25 0.75\nvt 1 0\nvt 0 1\nvn 0 0 2\nvn 0 1 0\nvn 1 0 0\n";

TEST(LoadObj, PositionOnlyFaceGetsSmoothNormalsAndZeroUvs) {
    Mesh mesh = onlyMesh(loadOne("obj-v", std::string(kTriangle) + "f 1 2 3\n"));
    ASSERT_EQ(mesh.positions.size(), 3u);
    EXPECT_EQ(mesh.positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(mesh.normals[i], glm::vec3(0, 0, 1)); // counter-clockwise seen from +z
        EXPECT_EQ(mesh.uvs[i], glm::vec2(0, 0));
    }
}

TEST(LoadObj, EveryIndexFormPicksItsAttributesAndFlipsV) {
    std::string head = std::string(kTriangle) + kUvsAndNormals;
    Mesh vt = onlyMesh(loadOne("obj-v-vt", head + "f 1/1 2/2 3/3\n"));
    EXPECT_EQ(vt.uvs[0], glm::vec2(0.25f, 0.25f)); // (u, 1 − v)
    EXPECT_EQ(vt.uvs[1], glm::vec2(1, 1));
    EXPECT_EQ(vt.normals[0], glm::vec3(0, 0, 1)); // no vn: smooth
    Mesh vn = onlyMesh(loadOne("obj-v-vn", head + "f 1//1 2//2 3//3\n"));
    EXPECT_EQ(vn.normals[0], glm::vec3(0, 0, 1)); // normalized from (0, 0, 2)
    EXPECT_EQ(vn.normals[2], glm::vec3(1, 0, 0));
    EXPECT_EQ(vn.uvs[0], glm::vec2(0, 0));
    Mesh all = onlyMesh(loadOne("obj-v-vt-vn", head + "f 3/2/3 2/3/2 1/1/1\n"));
    EXPECT_EQ(all.positions[0], glm::vec3(0, 1, 0));
    EXPECT_EQ(all.uvs[0], glm::vec2(1, 1));
    EXPECT_EQ(all.normals[0], glm::vec3(1, 0, 0));
    EXPECT_EQ(all.uvs[1], glm::vec2(0, 0));
    EXPECT_EQ(all.normals[1], glm::vec3(0, 1, 0));
}

TEST(LoadObj, NegativeIndicesCountBackFromTheLastOneRead) {
    Mesh mesh = onlyMesh(loadOne("obj-negative", "v 9 9 9\n" + std::string(kTriangle) + kUvsAndNormals +
                                                     "f -3/-3/-3 -2/-2/-2 -1/-1/-1\n"));
    EXPECT_EQ(mesh.positions[0], glm::vec3(0, 0, 0)); // not v 1 (9,9,9)
    EXPECT_EQ(mesh.positions[2], glm::vec3(0, 1, 0));
    EXPECT_EQ(mesh.uvs[0], glm::vec2(0.25f, 0.25f));
    EXPECT_EQ(mesh.normals[1], glm::vec3(0, 1, 0));
}

TEST(LoadObj, PolygonsBecomeTriangleFans) {
    std::string pentagon = "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\n";
    Mesh quad = onlyMesh(loadOne("obj-quad", pentagon + "f 1 2 3 4\n"));
    EXPECT_EQ(quad.triangleCount(), 2u);
    EXPECT_EQ(quad.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    Mesh five = onlyMesh(loadOne("obj-pentagon", pentagon + "f 1 2 3 4 5\n"));
    EXPECT_EQ(five.triangleCount(), 3u);
    EXPECT_EQ(five.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
}

TEST(LoadObj, VerticesAreSharedPerPositionUvNormalTriple) {
    std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 1\nvn 0 0 1\n";
    Mesh shared = onlyMesh(loadOne("obj-dedup", square + "f 1/1/1 2/1/1 3/1/1\nf 1/1/1 3/1/1 4/1/1\n"));
    EXPECT_EQ(shared.positions.size(), 4u);
    EXPECT_EQ(shared.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    Mesh split = onlyMesh(loadOne("obj-dedup-uv", square + "f 1/1/1 2/1/1 3/1/1\nf 1/2/1 3/1/1 4/1/1\n"));
    EXPECT_EQ(split.positions.size(), 5u); // v 1 with another vt is another vertex
}

// Two unit right triangles folded along the y axis: one in z = 0 (normal +z), one in x = 0
// (normal +x), sharing positions 1 and 2 but with different uvs there (a uv seam).
TEST(LoadObj, MissingNormalsAreSmoothedAcrossUvSeamsByPosition) {
    std::string fold = "v 0 0 0\nv 0 1 0\nv 1 0 0\nv 0 0 1\nvt 0 0\nvt 1 0\n"
                       "f 1/1 3/1 2/1\nf 1/2 2/2 4/2\n";
    Mesh mesh = onlyMesh(loadOne("obj-smooth-seam", fold));
    ASSERT_EQ(mesh.positions.size(), 6u);
    glm::vec3 both = glm::normalize(glm::vec3(1, 0, 1));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        glm::vec3 p = mesh.positions[i];
        glm::vec3 expected = p == glm::vec3(1, 0, 0)   ? glm::vec3(0, 0, 1)
                             : p == glm::vec3(0, 0, 1) ? glm::vec3(1, 0, 0)
                                                       : both;
        EXPECT_NEAR(glm::distance(mesh.normals[i], expected), 0.0f, 1e-6f) << "vertex " << i;
    }
}

TEST(LoadObj, FacesWithNormalsKeepThemBesideFacesWithout) {
    std::string obj = "v 0 0 0\nv 0 1 0\nv 1 0 0\nv 0 0 1\nvn 0 1 0\nvn 0 0 0\n"
                      "f 1//1 3//1 2//1\nf 1 2 4\nf 4//2 1//2 2//2\n";
    Mesh mesh = onlyMesh(loadOne("obj-mixed-normals", obj));
    EXPECT_EQ(mesh.normals[0], glm::vec3(0, 1, 0)); // from vn 1, untouched
    // Face 2 (no vn) and face 3 (a zero vn) get the smooth normal at position 4: the +x face
    // counted twice and, at position 4, nothing else.
    for (std::size_t i = 3; i < mesh.positions.size(); ++i)
        if (mesh.positions[i] == glm::vec3(0, 0, 1)) {
            EXPECT_NEAR(glm::distance(mesh.normals[i], glm::vec3(1, 0, 0)), 0.0f, 1e-6f) << "vertex " << i;
        }
}

TEST(LoadObj, CommentsBlankLinesContinuationsCrlfAndIgnoredStatements) {
    std::string obj = "# a comment\r\n\r\nmg 1\no thing\ng group\ns 1\n"
                      "v 0 0 0 # trailing comment\r\nv 1 0 0 0.5 0.5 0.5\nv 0 1 \\\n 0 1\n"
                      "l 1 2\np 3\nf 1 \\\n 2 \\\n 3\ns off\n";
    Mesh mesh = onlyMesh(loadOne("obj-syntax", obj));
    EXPECT_EQ(mesh.positions[1], glm::vec3(1, 0, 0)); // "v 1 0 0 0.5 0.5 0.5": x y z r g b
    EXPECT_EQ(mesh.positions[2], glm::vec3(0, 1, 0)); // "v 0 1 0 1": the w is ignored
    EXPECT_EQ(mesh.triangleCount(), 1u);
}

TEST(LoadObj, NumbersInEveryFormStrtodAccepts) {
    Mesh mesh = onlyMesh(loadOne("obj-numbers", "v +1.5 -2e1 .25\nv 1E-50 0 0\nv 0 1 0\nf 1 2 3\n"));
    EXPECT_EQ(mesh.positions[0], glm::vec3(1.5f, -20.0f, 0.25f));
    EXPECT_EQ(mesh.positions[1], glm::vec3(0, 0, 0)); // underflow is zero, not an error
}

TEST(LoadObj, OneObjectPerMaterialUsedInFirstUseOrder) {
    std::filesystem::path dir = writeFiles(
        "obj-materials",
        {{"m.obj", std::string("mtllib m.mtl\n") + kTriangle +
                       "f 1 2 3\nusemtl blue\nf 1 2 3\nusemtl red\nf 3 2 1\nusemtl blue\nf 2 3 1\nusemtl unused\n"},
         {"m.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\nnewmtl unused\n"}});
    std::vector<Object> objects = loadObj((dir / "m.obj").string());
    ASSERT_EQ(objects.size(), 3u);
    EXPECT_EQ(objects[0].mesh->name, "m"); // before any usemtl: the default material
    EXPECT_EQ(objects[0].material.diffuse, glm::vec3(1));
    EXPECT_EQ(objects[0].material.diffuseMap, nullptr);
    EXPECT_EQ(objects[1].mesh->name, "blue");
    EXPECT_EQ(objects[1].material.diffuse, glm::vec3(0, 0, 1));
    EXPECT_EQ(objects[1].mesh->triangleCount(), 2u);
    EXPECT_EQ(objects[2].mesh->name, "red");
    EXPECT_EQ(objects[2].mesh->triangleCount(), 1u);
    EXPECT_EQ(objects[2].world, glm::mat4(1.0f));
}

} // namespace
} // namespace phong
