// glTF sparse accessors (§3.6.2.3): substitutions over a bufferView or over zeros, and each
// malformed sparse block refused with its own message (exit 3).

#include "scene/assets.hpp"
#include "scene/gltf_test_files.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

using testing::Container;
using testing::errorMessage;
using testing::GltfBuilder;
using testing::triangleGltf;

// Replaces element 2 of the triangle's POSITION accessor (0) by (0, 2, 0), sparse.
GltfBuilder sparseTriangle(std::vector<std::uint16_t> indices = {2}, std::vector<float> values = {0, 2, 0}) {
    GltfBuilder b = triangleGltf();
    std::size_t iv = b.view(indices.data(), indices.size() * 2);
    std::size_t vv = b.view(values.data(), values.size() * 4);
    b.json["accessors"][0]["sparse"] = {{"count", indices.size()},
                                        {"indices", {{"bufferView", iv}, {"componentType", 5123}}},
                                        {"values", {{"bufferView", vv}}}};
    return b;
}

std::string write(const GltfBuilder& b, const std::string& folder) {
    return b.write(testing::freshTempDir(folder), "a.gltf", Container::DataUri);
}

TEST(LoadGltfSparse, SubstitutesTheNamedElements) {
    LoadedAsset asset = loadGltf(write(sparseTriangle(), "gltf-sparse"));
    ASSERT_EQ(asset.objects.size(), 1u);
    EXPECT_EQ(asset.objects[0].mesh->positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}}));
}

TEST(LoadGltfSparse, WithoutABufferViewTheBaseIsZeros) {
    GltfBuilder b = sparseTriangle({1, 2}, {1, 0, 0, 0, 1, 0});
    b.json["accessors"][0].erase("bufferView");
    LoadedAsset asset = loadGltf(write(b, "gltf-sparse-zeros"));
    EXPECT_EQ(asset.objects.at(0).mesh->positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
}

TEST(LoadGltfSparse, MalformedBlocksAreErrors) {
    const std::string pointer = ": /accessors/0/sparse";
    std::string path = write(sparseTriangle({2, 1}, {0, 2, 0, 0, 3, 0}), "gltf-sparse-order");
    EXPECT_EQ(errorMessage([&] { loadGltf(path); }, ExitCode::BadInput),
              path + pointer + "/indices: index 1 (element 1) is not increasing or not below the accessor's count 3");
    path = write(sparseTriangle({3}), "gltf-sparse-range");
    EXPECT_EQ(errorMessage([&] { loadGltf(path); }, ExitCode::BadInput),
              path + pointer + "/indices: index 3 (element 0) is not increasing or not below the accessor's count 3");
    path = write(sparseTriangle({2}, {0, 2}), "gltf-sparse-short");
    EXPECT_EQ(errorMessage([&] { loadGltf(path); }, ExitCode::BadInput),
              path + pointer + "/values: reads 12 bytes, past the end of its bufferView (8 bytes)");
    GltfBuilder b = sparseTriangle();
    b.json["accessors"][0]["sparse"]["count"] = 4;
    path = write(b, "gltf-sparse-count");
    EXPECT_EQ(errorMessage([&] { loadGltf(path); }, ExitCode::BadInput),
              path + pointer + "/count: expected an integer in [1, 3] (the accessor's count)");
}

} // namespace
} // namespace phong

namespace phong {
namespace {

// Morph targets at the mesh's default weights: POSITION += Σ weight · delta.
TEST(LoadGltfMorph, TargetsApplyAtTheMeshsDefaultWeights) {
    GltfBuilder b = testing::triangleGltf();
    std::vector<float> up{0, 0, 1, 0, 0, 1, 0, 0, 1}, right{1, 0, 0, 0, 0, 0, 0, 0, 0};
    std::size_t t0 = b.data(up, 5126, "VEC3"), t1 = b.data(right, 5126, "VEC3");
    b.json["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", t0}}, {{"POSITION", t1}}};
    b.json["meshes"][0]["weights"] = {0.5, 2.0};
    LoadedAsset asset = loadGltf(write(b, "gltf-morph"));
    EXPECT_EQ(asset.objects.at(0).mesh->positions, (std::vector<glm::vec3>{{2, 0, 0.5f}, {1, 0, 0.5f}, {0, 1, 0.5f}}));
}

// A camera node: eye at its origin looking down its −Z, +Y up; yfov in radians → fovy degrees.
TEST(LoadGltfCameras, ACameraNodeGivesEyeDirectionUpFovyAndClipPlanes) {
    GltfBuilder b = testing::triangleGltf();
    b.json["cameras"] = {
        {{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"zfar", 50}}}},
        {{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 5}}}}};
    b.node({{"camera", 0}, {"translation", {0, 0, 5}}});
    b.node({{"camera", 1}});
    b.scene({0, 1, 2});
    LoadedAsset asset = loadGltf(write(b, "gltf-camera"));
    ASSERT_EQ(asset.cameras.size(), 2u);
    ASSERT_TRUE(asset.cameras[0].has_value());
    const CameraRequest& c = *asset.cameras[0];
    EXPECT_EQ(*c.eye, glm::vec3(0, 0, 5));
    EXPECT_EQ(*c.at, glm::vec3(0, 0, 4));
    EXPECT_EQ(*c.up, glm::vec3(0, 1, 0));
    EXPECT_FLOAT_EQ(*c.fovy, float(glm::degrees(0.5)));
    EXPECT_FLOAT_EQ(*c.near, 0.1f);
    EXPECT_FLOAT_EQ(*c.far, 50.0f);
    EXPECT_FALSE(asset.cameras[1].has_value()); // orthographic: not drawn
}

} // namespace
} // namespace phong
