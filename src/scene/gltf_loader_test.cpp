// Tests of loadGltf on documents the tests build themselves: the three containers, index and
// uv component types, flat normals, node transforms and their order, scene choice, materials
// in Phong terms, textures and KHR_lights_punctual.

#include "image/png.hpp"
#include "scene/assets.hpp"
#include "scene/gltf_materials.hpp"
#include "scene/gltf_test_files.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace phong {
namespace {

using testing::Container;
using testing::GltfBuilder;
using testing::triangleGltf;

constexpr float kEps = 1e-5f;

void expectNear(glm::vec3 a, glm::vec3 b) {
    EXPECT_NEAR(a.x, b.x, kEps);
    EXPECT_NEAR(a.y, b.y, kEps);
    EXPECT_NEAR(a.z, b.z, kEps);
}

LoadedAsset load(const GltfBuilder& b, const std::string& folder, Container c = Container::DataUri) {
    std::filesystem::path dir = testing::freshTempDir(folder);
    return loadGltf(b.write(dir, c == Container::Glb ? "a.glb" : "a.gltf", c));
}

Bytes pngBytes(const Image& image, const std::string& folder) {
    std::filesystem::path path = testing::freshTempDir(folder) / "t.png";
    writePng(image, path.string());
    return testing::readBytes(path);
}

TEST(LoadGltf, EveryContainerGivesTheSameTriangle) {
    for (Container c : {Container::DataUri, Container::ExternalBin, Container::Glb}) {
        SCOPED_TRACE(int(c));
        LoadedAsset asset = load(triangleGltf(), "gltf-containers", c);
        ASSERT_EQ(asset.objects.size(), 1u);
        const Mesh& m = *asset.objects[0].mesh;
        EXPECT_EQ(m.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
        EXPECT_EQ(m.normals, (std::vector<glm::vec3>(3, {0, 0, 1})));
        EXPECT_EQ(m.uvs, (std::vector<glm::vec2>{{0, 0}, {1, 0}, {0, 1}})); // glTF's uv as is
        EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2}));
        EXPECT_EQ(asset.objects[0].world, glm::mat4(1.0f));
        EXPECT_TRUE(asset.lights.empty());
    }
}

TEST(LoadGltf, EveryIndexComponentTypeIsRead) {
    GltfBuilder b = triangleGltf();
    std::vector<std::uint8_t> u8{2, 1, 0, 0};
    std::vector<std::uint32_t> u32{1, 2, 0};
    b.json["accessors"].push_back(b.json["accessors"][3]);
    b.json["accessors"][4]["bufferView"] = b.view(u8.data(), 3);
    b.json["accessors"][4]["componentType"] = 5121;
    b.json["accessors"][5] = b.json["accessors"][4];
    b.json["accessors"][5]["bufferView"] = b.view(u32.data(), 12);
    b.json["accessors"][5]["componentType"] = 5125;
    b.json["meshes"][0]["primitives"].push_back(b.json["meshes"][0]["primitives"][0]);
    b.json["meshes"][0]["primitives"].push_back(b.json["meshes"][0]["primitives"][0]);
    b.json["meshes"][0]["primitives"][1]["indices"] = 4;
    b.json["meshes"][0]["primitives"][2]["indices"] = 5;
    LoadedAsset asset = load(b, "gltf-index-types");
    ASSERT_EQ(asset.objects.size(), 3u); // one Object per primitive
    EXPECT_EQ(asset.objects[0].mesh->indices, (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_EQ(asset.objects[1].mesh->indices, (std::vector<std::uint32_t>{2, 1, 0}));
    EXPECT_EQ(asset.objects[2].mesh->indices, (std::vector<std::uint32_t>{1, 2, 0}));
}

TEST(LoadGltf, NormalizedIntegerUvsAreScaledToZeroOne) {
    GltfBuilder b = triangleGltf();
    std::vector<std::uint8_t> u8{0, 255, 51, 0, 255, 255, 0, 0};
    std::vector<std::uint16_t> u16{65535, 0, 0, 65535, 0, 0};
    std::size_t a8 = b.accessor(b.view(u8.data(), 6), 5121, 3, "VEC2", true);
    std::size_t a16 = b.accessor(b.view(u16.data(), 12), 5123, 3, "VEC2", true);
    b.json["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = a8;
    EXPECT_EQ(load(b, "gltf-uv8").objects[0].mesh->uvs, (std::vector<glm::vec2>{{0, 1}, {0.2f, 0}, {1, 1}}));
    b.json["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = a16;
    EXPECT_EQ(load(b, "gltf-uv16").objects[0].mesh->uvs, (std::vector<glm::vec2>{{1, 0}, {0, 1}, {0, 0}}));
}

TEST(LoadGltf, WithoutIndicesAndNormalsEachTriangleGetsItsFlatNormal) {
    GltfBuilder b;
    std::vector<float> positions{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0}; // z = 0 and y = 0
    b.mesh({{"attributes", {{"POSITION", b.data(positions, 5126, "VEC3")}}}});
    b.node({{"mesh", 0}});
    LoadedAsset asset = load(b, "gltf-flat");
    const Mesh& m = *asset.objects.at(0).mesh;
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(m.normals, (std::vector<glm::vec3>{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}}));
    EXPECT_TRUE(m.uvs.empty());
}

TEST(LoadGltf, NodeTransformsComposeParentTimesChild) {
    // Parent translates by (10, 0, 0); its child rotates 90° about z. Right order: the child's
    // vertex (1, 0, 0) turns to (0, 1, 0), then moves to (10, 1, 0). The wrong order would give (0, 11, 0).
    GltfBuilder b = triangleGltf();
    b.json["nodes"] = nlohmann::json::array();
    b.node({{"translation", {10, 0, 0}}, {"children", {1}}});
    float s = std::sqrt(0.5f);
    b.node({{"rotation", {0, 0, s, s}}, {"mesh", 0}});
    LoadedAsset asset = load(b, "gltf-hierarchy");
    ASSERT_EQ(asset.objects.size(), 1u);
    expectNear(glm::vec3(asset.objects[0].world * glm::vec4(1, 0, 0, 1)), {10, 1, 0});
}

TEST(LoadGltf, MatrixAndScaleAreApplied) {
    GltfBuilder b = triangleGltf();
    b.json["nodes"] = nlohmann::json::array();
    b.node({{"matrix", {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1}}, {"children", {1}}}); // column-major
    b.node({{"scale", {1, 3, 1}}, {"translation", {0, 0, 5}}, {"mesh", 0}});
    glm::mat4 world = load(b, "gltf-matrix").objects.at(0).world;
    // Child: scale then translate → (0, 3, 5); parent: ×2 then + (1, 2, 3) → (1, 8, 13).
    expectNear(glm::vec3(world * glm::vec4(0, 1, 0, 1)), {1, 8, 13});
}

TEST(LoadGltf, TheDefaultSceneChoosesTheNodes) {
    GltfBuilder b = triangleGltf();
    b.node({{"mesh", 0}, {"translation", {0, 7, 0}}});
    b.json["scenes"] = {{{"nodes", {0}}}, {{"nodes", {1}}}};
    b.json["scene"] = 1;
    LoadedAsset asset = load(b, "gltf-scene");
    ASSERT_EQ(asset.objects.size(), 1u);
    EXPECT_EQ(asset.objects[0].world[3], glm::vec4(0, 7, 0, 1));
    b.json.erase("scenes");
    b.json.erase("scene");
    EXPECT_EQ(load(b, "gltf-roots").objects.size(), 2u); // no scenes: every root node
}

TEST(LoadGltf, NonTriangleModesAreSkippedWithAWarning) {
    GltfBuilder b = triangleGltf();
    b.json["meshes"][0]["primitives"].push_back(b.json["meshes"][0]["primitives"][0]);
    b.json["meshes"][0]["primitives"][0]["mode"] = 1;
    std::filesystem::path dir = testing::freshTempDir("gltf-lines");
    std::string path = b.write(dir, "a.gltf", Container::DataUri);
    ::testing::internal::CaptureStderr();
    LoadedAsset asset = loadGltf(path);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(),
              path + ": warning: /meshes/0/primitives/0: mode 1 skipped (only TRIANGLES, mode 4, is drawn)\n");
    EXPECT_EQ(asset.objects.size(), 1u);
}

TEST(LoadGltf, MaterialsMapToPhongTerms) {
    GltfBuilder b = triangleGltf();
    b.json["materials"] = {
        {{"pbrMetallicRoughness",
          {{"baseColorFactor", {0.5, 0.25, 1.0, 0.75}}, {"metallicFactor", 0.5}, {"roughnessFactor", 0.5}}},
         {"emissiveFactor", {0.1, 0.2, 0.3}},
         {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 2.0}}}}}}};
    b.json["meshes"][0]["primitives"][0]["material"] = 0;
    Material m = load(b, "gltf-material").objects.at(0).material;
    // F0 = mix(0.04, base, 0.5) = (0.27, 0.145, 0.52); g = (1 − 0.5)² = 0.25.
    expectNear(m.diffuse, {0.4525f, 0.23375f, 0.89f});        // base × 0.5 + F0 × 0.75
    expectNear(m.specular, {0.320625f, 0.1721875f, 0.6175f}); // F0 × 0.25 × (30 + 8) / 8
    EXPECT_FLOAT_EQ(m.shininess, 30.0f);                      // 2 / 0.5⁴ − 2
    expectNear(m.ambient, {0.0905f, 0.04675f, 0.178f});       // 0.2 × md
    expectNear(m.emissive, {0.2f, 0.4f, 0.6f});               // × emissiveStrength
    EXPECT_FLOAT_EQ(m.opacity, 0.75f);
    EXPECT_EQ(m.diffuseMap, nullptr);
    EXPECT_FLOAT_EQ(gltf::shininessFromRoughness(1.0f), 1.0f);    // 2 − 2 = 0, clamped up
    EXPECT_FLOAT_EQ(gltf::shininessFromRoughness(0.0f), 1000.0f); // a mirror, clamped down
    // glTF's default material (metallic 1, roughness 1): white diffuse, no highlight.
    gltf::PhongTerms byDefault = gltf::phongFromMetallicRoughness(glm::vec3(1.0f), 1.0f, 1.0f);
    expectNear(byDefault.md, glm::vec3(1.0f));
    expectNear(byDefault.ms, glm::vec3(0.0f));
}

TEST(LoadGltf, TexturesFromDataUrisAndBufferViewsAreSharedAndKeepTheirWrap) {
    Image texel(2, 1);
    texel.pixels = {255, 0, 0, 255, 0, 0, 255, 255};
    Bytes png = pngBytes(texel, "gltf-texture-png");
    GltfBuilder b = triangleGltf();
    std::size_t view = b.view(png.data(), png.size());
    b.json["images"] = {{{"uri", "data:image/png;base64," + GltfBuilder::base64(png)}},
                        {{"bufferView", view}, {"mimeType", "image/png"}}};
    b.json["samplers"] = {{{"wrapS", 33071}, {"wrapT", 33071}}};
    b.json["textures"] = {{{"source", 0}}, {{"source", 1}, {"sampler", 0}}};
    b.json["materials"] = {
        {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}, {"emissiveTexture", {{"index", 1}}}},
        {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    b.json["meshes"][0]["primitives"][0]["material"] = 0;
    b.json["meshes"][0]["primitives"].push_back(b.json["meshes"][0]["primitives"][0]);
    b.json["meshes"][0]["primitives"][1]["material"] = 1;
    LoadedAsset asset = load(b, "gltf-texture", Container::Glb);
    const Material& m = asset.objects.at(0).material;
    ASSERT_NE(m.diffuseMap, nullptr);
    ASSERT_NE(m.emissiveMap, nullptr);
    EXPECT_EQ(m.diffuseMap->levels[0].pixels, texel.pixels);
    EXPECT_EQ(m.emissiveMap->levels[0].pixels, texel.pixels);
    EXPECT_EQ(m.diffuseMap->wrap, Wrap::Repeat);
    EXPECT_EQ(m.emissiveMap->wrap, Wrap::ClampToEdge);
    EXPECT_EQ(asset.objects.at(1).material.diffuseMap, m.diffuseMap); // one image, one texture
}

TEST(LoadGltf, PunctualLightsArePlacedByTheirNodes) {
    GltfBuilder b = triangleGltf();
    b.json["extensionsUsed"] = {"KHR_lights_punctual"};
    b.json["extensions"] = {{"KHR_lights_punctual",
                             {{"lights",
                               {{{"type", "directional"}, {"color", {1, 0.5, 0}}, {"intensity", 2}},
                                {{"type", "point"}},
                                {{"type", "spot"}, {"spot", {{"innerConeAngle", 0.5}, {"outerConeAngle", 1.0}}}}}}}}};
    // Rotated −90° about x, a light's −Z (where it shines) points down −Y.
    float s = std::sqrt(0.5f);
    b.node({{"rotation", {-s, 0, 0, s}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    b.node({{"translation", {1, 2, 3}}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    b.node({{"translation", {0, 5, 0}},
            {"rotation", {-s, 0, 0, s}},
            {"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
    LoadedAsset asset = load(b, "gltf-lights");
    ASSERT_EQ(asset.lights.size(), 3u);
    const Light& sun = asset.lights[0];
    EXPECT_EQ(sun.type, LightType::Directional);
    expectNear(sun.direction, {0, 1, 0}); // to the light: up, where it shines from
    expectNear(sun.diffuse, {2, 1, 0});   // color × intensity
    expectNear(sun.specular, {2, 1, 0});
    expectNear(sun.ambient, {0, 0, 0});
    EXPECT_EQ(asset.lights[1].type, LightType::Point);
    expectNear(asset.lights[1].position, {1, 2, 3});
    expectNear(asset.lights[1].attenuation, {0, 0, 1}); // 1/d²
    const Light& spot = asset.lights[2];
    EXPECT_EQ(spot.type, LightType::Spot);
    expectNear(spot.position, {0, 5, 0});
    expectNear(spot.spotDirection, {0, -1, 0});
    EXPECT_FLOAT_EQ(spot.cosInner, std::cos(0.5f));
    EXPECT_FLOAT_EQ(spot.cosOuter, std::cos(1.0f));
}

} // namespace
} // namespace phong
