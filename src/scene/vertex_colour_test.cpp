// Vertex colours and doubleSided as the loaders read them (issue 13): OBJ `v x y z r g b`, glTF
// COLOR_0 (float, normalized unsigned byte and short, VEC3 and VEC4) with each bad accessor's
// message, glTF materials' doubleSided, and seam welding that keeps coloured corners apart.
#include "scene/assets.hpp"
#include "scene/gltf_test_files.hpp"
#include "scene/weld.hpp"
#include "support/error_expect.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace phong {
namespace {

using testing::Container;
using testing::errorMessage;
using testing::GltfBuilder;
using testing::triangleGltf;

Mesh objMesh(const std::string& folder, const std::string& obj) {
    std::vector<Object> objects = loadObj((testing::writeFiles(folder, {{"m.obj", obj}}) / "m.obj").string());
    EXPECT_EQ(objects.size(), 1u);
    return *objects.at(0).mesh;
}

TEST(VertexColours, ObjSixNumberVerticesGiveOneColourPerVertex) {
    Mesh m = objMesh("colour-obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 0.5\nf 1 2 3\n");
    EXPECT_EQ(m.colours, (std::vector<glm::vec3>{{1, 0, 0}, {0, 1, 0}, {0, 0, 0.5f}}));
    EXPECT_FALSE(objMesh("colour-obj-none", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").hasColours());
}

// Once one v has a colour, the others are white, before it and after it, in every object.
TEST(VertexColours, ObjVerticesWithoutAColourAreWhite) {
    Mesh m = objMesh("colour-obj-mixed", "v 0 0 0\nv 1 0 0\nv 1 1 1\nf 1 2 3\n"
                                         "v 0 1 0 0 0 1\nv 1 1 0\nf 1 2 4\nf 2 5 4\n");
    ASSERT_EQ(m.colours.size(), m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        EXPECT_EQ(m.colours[i], m.positions[i] == glm::vec3(0, 1, 0) ? glm::vec3(0, 0, 1) : glm::vec3(1)) << i;
}

// Two v at one point with different colours are two vertices: the colour belongs to the
// position index, which is part of a vertex's (v, vt, vn) identity.
TEST(VertexColours, ObjCoincidentVerticesOfDifferentColoursStayApart) {
    Mesh m = objMesh("colour-obj-seam", "v 0 0 0 1 0 0\nv 1 0 0 1 0 0\nv 0 1 0 1 0 0\n"
                                        "v 0 0 0 0 1 0\nv 0 1 0 0 1 0\nv -1 0 0 0 1 0\nf 1 2 3\nf 4 5 6\n");
    EXPECT_EQ(m.positions.size(), 6u);
    EXPECT_EQ(m.colours[0], glm::vec3(1, 0, 0));
    EXPECT_EQ(m.colours[3], glm::vec3(0, 1, 0));
}

TEST(VertexColours, ObjNegativeColourIsAnError) {
    std::filesystem::path dir = testing::writeFiles("colour-obj-bad", {{"m.obj", "v 0 0 0 1 -1 0\nf 1 1 1\n"}});
    std::string path = (dir / "m.obj").string();
    EXPECT_EQ(errorMessage([&] { loadObj(path); }, ExitCode::BadInput),
              path + ":1: a vertex colour must be ≥ 0 (r g b after x y z)");
}

TEST(VertexColours, WeldSnapsPositionsButKeepsEachCornersColour) {
    Mesh m;
    m.positions = {{1, 2, 3}, {1.00003f, 2, 3}};
    m.normals = {{0, 1, 0}, {0, 1, 0}};
    m.colours = {{1, 0, 0}, {0, 0, 1}};
    const std::vector<std::uint32_t> both{0, 1};
    EXPECT_EQ(weldCoincidentVertices(m, both), 1u);
    EXPECT_EQ(m.positions[0], m.positions[1]);
    EXPECT_EQ(m.colours, (std::vector<glm::vec3>{{1, 0, 0}, {0, 0, 1}}));
}

// triangleGltf with COLOR_0 = `values` of `componentType` and `type`.
GltfBuilder colouredTriangle(const auto& values, int componentType, const char* type, bool normalized) {
    GltfBuilder b = triangleGltf();
    std::size_t c = b.data(values, componentType, type, normalized);
    b.json["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = c;
    return b;
}

Mesh gltfMesh(const GltfBuilder& b, const std::string& folder) {
    std::string path = b.write(testing::freshTempDir(folder), "a.gltf", Container::DataUri);
    return *loadGltf(path).objects.at(0).mesh;
}

TEST(VertexColours, GltfColour0InEveryAllowedForm) {
    const std::vector<glm::vec3> expected{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    std::vector<float> vec3{1, 0, 0, 0, 1, 0, 0, 0, 1};
    EXPECT_EQ(gltfMesh(colouredTriangle(vec3, 5126, "VEC3", false), "colour-f3").colours, expected);
    std::vector<std::uint8_t> ubyte{255, 0, 0, 7, 0, 255, 0, 7, 0, 0, 255, 7}; // alpha dropped
    EXPECT_EQ(gltfMesh(colouredTriangle(ubyte, 5121, "VEC4", true), "colour-u4").colours, expected);
    std::vector<std::uint16_t> ushort{65535, 0, 0, 0, 65535, 0, 0, 0, 65535};
    EXPECT_EQ(gltfMesh(colouredTriangle(ushort, 5123, "VEC3", true), "colour-s3").colours, expected);
}

// Without NORMAL the loader makes flat normals and a vertex per corner: the colours follow.
TEST(VertexColours, GltfFlatShadedPrimitiveKeepsItsColours) {
    std::vector<float> vec3{1, 0, 0, 0, 1, 0, 0, 0, 1};
    GltfBuilder b = colouredTriangle(vec3, 5126, "VEC3", false);
    b.json["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
    EXPECT_EQ(gltfMesh(b, "colour-flat").colours, (std::vector<glm::vec3>{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
}

// loadGltf's message for `b`, less the file's path.
std::string gltfError(const GltfBuilder& b, const std::string& folder) {
    std::string path = b.write(testing::freshTempDir(folder), "a.gltf", Container::DataUri);
    std::string message = errorMessage([&] { loadGltf(path); }, ExitCode::BadInput);
    EXPECT_EQ(message.substr(0, path.size()), path);
    return message.substr(std::min(path.size(), message.size()));
}

TEST(VertexColours, GltfBadColour0AccessorsAreErrors) {
    const std::string at = ": /meshes/0/primitives/0/attributes/COLOR_0";
    std::vector<float> scalar{1, 1, 1};
    EXPECT_EQ(gltfError(colouredTriangle(scalar, 5126, "SCALAR", false), "colour-scalar"),
              ": /accessors/4/type: COLOR_0 must be VEC3 or VEC4, got 'SCALAR'");
    std::vector<float> two{1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}; // 4 colours for 3 positions
    EXPECT_EQ(gltfError(colouredTriangle(two, 5126, "VEC3", false), "colour-count"),
              at + ": has 4 elements, POSITION has 3");
    std::vector<std::uint8_t> raw{255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0};
    EXPECT_EQ(gltfError(colouredTriangle(raw, 5121, "VEC4", false), "colour-raw"),
              at + ": accessor 4 must be normalized (integer components)");
    std::vector<std::int8_t> signedBytes{127, 0, 0, 0, 127, 0, 0, 0, 127, 0, 0, 0};
    EXPECT_EQ(gltfError(colouredTriangle(signedBytes, 5120, "VEC4", true), "colour-byte"),
              ": /accessors/4/componentType: componentType 5120 is not allowed here");
    std::vector<float> negative{1, 0, 0, 0, -1, 0, 0, 0, 1};
    EXPECT_EQ(gltfError(colouredTriangle(negative, 5126, "VEC3", false), "colour-negative"),
              at + ": accessor 4 (COLOR_0) holds a colour below 0");
}

TEST(DoubleSided, GltfMaterialsDoubleSidedIsReadAndDefaultsToFalse) {
    GltfBuilder b = triangleGltf();
    b.json["materials"] = {{{"doubleSided", true}}, nlohmann::json::object()};
    b.json["meshes"][0]["primitives"][0]["material"] = 0;
    b.json["meshes"].push_back(b.json["meshes"][0]);
    b.json["meshes"][1]["primitives"][0]["material"] = 1;
    b.node({{"mesh", 1}});
    std::string path = b.write(testing::freshTempDir("double-sided-read"), "a.gltf", Container::DataUri);
    LoadedAsset asset = loadGltf(path);
    ASSERT_EQ(asset.objects.size(), 2u);
    EXPECT_TRUE(asset.objects[0].material.doubleSided);
    EXPECT_FALSE(asset.objects[1].material.doubleSided);
    b.json["materials"][0]["doubleSided"] = 1;
    EXPECT_EQ(gltfError(b, "double-sided-bad"), ": /materials/0/doubleSided: expected true or false");
}

} // namespace
} // namespace phong
