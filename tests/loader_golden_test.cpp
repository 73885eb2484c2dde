// Golden images of what loaders now draw instead of dropping or mangling (issue 13): a concave
// polygon ear-clipped (as a fan it covered its notch) and a glTF morph target at its default
// weight, each from a small hand-written asset, framed and lit as the CLI does it, on both
// back ends against one file. Regenerate with `make golden` after looking at the images.
#include "scene/assets.hpp"
#include "scene/gltf_test_files.hpp"
#include "support/image_expect.hpp"
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace phong::testing {
namespace {

bool updating() {
    const char* u = std::getenv("PHONG_UPDATE_GOLDEN");
    return u && std::string(u) == "1";
}

void checkGolden(const std::string& name, const std::string& meshFile) {
    Scene scene;
    scene.objects = loadMesh(meshFile);
    scene.camera = frameObjects(scene.objects, {}, 1.0f);
    scene.lights = {framedSun(scene.camera)};
    RenderOptions o;
    o.width = o.height = 128;
    Image gl = glRenderer().render(scene, o);
    EXPECT_TRUE(matchesGolden(gl, name, Tolerance{}));
    if (updating()) return;
    EXPECT_TRUE(matchesGolden(softRenderer().render(scene, o), name, Tolerance{}));
}

// An arrow head, its notch at the bottom, facing +z: one `f` of four corners.
TEST(LoaderGolden, ConcavePolygonIsEarClipped) {
    auto dir = freshTempDir("golden-concave");
    writeText(dir / "arrow.obj", "v 0 0 0\nv 1 1 0\nv 2 0 0\nv 1 2 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n");
    checkGolden("concave-arrow", (dir / "arrow.obj").string());
}

// A unit triangle whose morph target (weight 1) lifts its top corner to y = 2.
TEST(LoaderGolden, MorphTargetAtItsDefaultWeight) {
    GltfBuilder b = triangleGltf();
    std::vector<float> lift{0, 0, 0, 0, 0, 0, 0, 1, 0};
    std::size_t t = b.data(lift, 5126, "VEC3");
    b.json["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", t}}};
    b.json["meshes"][0]["weights"] = {1.0};
    checkGolden("morph-triangle", b.write(freshTempDir("golden-morph"), "m.gltf", Container::DataUri));
}

} // namespace
} // namespace phong::testing
