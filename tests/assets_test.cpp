// End-to-end tests of real assets: a multi-object scene file (teapot, scaled sphere and plane
// with their own materials, a glTF with a node hierarchy and a point light) drawn by soft and
// gl within the back-end tolerance, and the same mesh as OBJ and as glTF drawing the same
// image, which checks both loaders' uv conventions against each other.

#include "image/png.hpp"
#include "scene/gltf_test_files.hpp"
#include "scene/scene_file.hpp"
#include "support/image_expect.hpp"
#include "support/scenes.hpp"

#include <gtest/gtest.h>

namespace phong::testing {
namespace {

RenderOptions sized(int w, int h) {
    RenderOptions o;
    o.width = w;
    o.height = h;
    return o;
}

// A unit quad in z = 0 (two triangles) with uvs that put the image's top row at y = 1.
GltfBuilder quadGltf() {
    GltfBuilder b;
    std::vector<float> positions{-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    std::vector<float> normals{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    std::vector<float> uvs{0, 1, 1, 1, 1, 0, 0, 0}; // glTF: v = 0 is the top row
    std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};
    std::size_t p = b.data(positions, 5126, "VEC3"), n = b.data(normals, 5126, "VEC3");
    std::size_t t = b.data(uvs, 5126, "VEC2"), i = b.data(indices, 5125, "SCALAR");
    b.mesh({{"attributes", {{"POSITION", p}, {"NORMAL", n}, {"TEXCOORD_0", t}}}, {"indices", i}});
    return b;
}

const char* kQuadObj = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                       "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";

TEST(Assets, GltfAndObjOfTheSameMeshRenderTheSameImage) {
    std::filesystem::path dir = writeFiles("assets-same-mesh", {{"quad.obj", kQuadObj}});
    GltfBuilder b = quadGltf();
    b.node({{"mesh", 0}});
    std::string gltf = b.write(dir, "quad.glb", Container::Glb);
    Material material; // the same material on both: only geometry and uvs come from the files
    material.diffuseMap = quadrantTexture(64);
    material.shininess = 20.0f;
    auto render = [&](const std::string& path) {
        Scene scene;
        scene.objects = loadMesh(path);
        for (Object& o : scene.objects) o.material = material;
        scene.camera.eye = {0.5f, 0.8f, 4.0f};
        scene.camera.at = glm::vec3(0.0f);
        scene.camera.near = 1.0f;
        scene.camera.far = 10.0f;
        return softRenderer().render(scene, sized(96, 64));
    };
    Image fromObj = render((dir / "quad.obj").string());
    Image fromGltf = render(gltf);
    EXPECT_TRUE(imagesMatch(fromGltf, fromObj, Tolerance{99.0, 1, 1.0}, "assets-gltf-vs-obj"));
    // The quad's top-left corner shows the texture's top-left quadrant (red), in both.
    const std::uint8_t* topLeft = fromObj.at(40, 22);
    EXPECT_GT(topLeft[0], 2 * topLeft[1]);
}

TEST(Assets, MultiObjectSceneFileSoftMatchesGl) {
    std::filesystem::path dir = testing::freshTempDir("assets-multi");
    // A glTF of two quads: a parent moved up and its child turned 90° about y, and a point light.
    GltfBuilder b = quadGltf();
    b.json["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.4, 1.0, 1.0}},
                                                       {"metallicFactor", 0.0}, {"roughnessFactor", 0.5}}}}};
    b.json["meshes"][0]["primitives"][0]["material"] = 0;
    b.json["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}, {"intensity", 400}}}}}}};
    float s = std::sqrt(0.5f);
    b.node({{"translation", {0, 4, 0}}, {"scale", {4, 4, 4}}, {"mesh", 0}, {"children", {1}}});
    b.node({{"rotation", {0, s, 0, s}}, {"mesh", 0}});
    b.node({{"translation", {0, 20, 20}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    b.scene({0, 2});
    b.write(dir, "quads.gltf", Container::ExternalBin);
    writeText(dir / "scene.json", R"({
  "camera": {"eye": [30, 25, 40], "at": [0, 2, 0], "near": 5, "far": 200},
  "lights": [{"type": "directional", "direction": [1, 2, 1]}],
  "objects": [
    {"mesh": "builtin:teapot:6", "transform": {"translate": [-8, 0, 0], "scale": 0.6},
     "material": {"specular": [0.5, 0.5, 0.5], "shininess": 30}},
    {"mesh": "builtin:sphere:16", "transform": {"translate": [12, 3, -4], "scale": [0.4, 0.6, 0.4]},
     "material": {"diffuse": [1, 0.3, 0.2], "emissive": [0.05, 0, 0]}},
    {"mesh": "builtin:plane", "transform": {"translate": [0, -6, 0], "rotate": [0, 30, 0]},
     "material": {"diffuse": [0.5, 0.8, 0.5], "ambient": [0.1, 0.1, 0.1], "shininess": 5}},
    {"mesh": "quads.gltf", "transform": {"translate": [0, 0, 8]}}
  ]})");
    SceneFile file = loadSceneFile((dir / "scene.json").string());
    ASSERT_EQ(file.scene.objects.size(), 5u);  // teapot, sphere, plane, two quads
    ASSERT_EQ(file.scene.lights.size(), 2u);   // the file's sun and the glTF's point light
    EXPECT_EQ(file.scene.lights[1].position, glm::vec3(0, 20, 28));
    Image gl = glRenderer().render(file.scene, sized(200, 150));
    Image soft = softRenderer().render(file.scene, sized(200, 150));
    EXPECT_TRUE(imagesMatch(soft, gl, Tolerance{}, "assets-multi-object"));
}

} // namespace
} // namespace phong::testing
