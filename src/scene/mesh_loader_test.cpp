// Tests of loadMesh: built-ins with the brick map, file formats chosen by extension, and the
// errors for what it cannot load.

#include "scene/assets.hpp"
#include "scene/obj_test_files.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

using testing::errorMessage;

TEST(LoadMesh, BuiltinsAreTheBuiltinMeshesWearingTheBrickMap) {
    struct Builtin {
        const char* spec;
        std::size_t triangles;
    } builtins[] = {{"builtin:teapot", makeTeapot().triangleCount()},
                    {"builtin:sphere", makeSphere().triangleCount()},
                    {"builtin:cube", makeCube().triangleCount()},
                    {"builtin:plane", makePlane().triangleCount()}};
    for (const Builtin& b : builtins) {
        SCOPED_TRACE(b.spec);
        std::vector<Object> objects = loadMesh(b.spec);
        ASSERT_EQ(objects.size(), 1u);
        EXPECT_EQ(objects[0].mesh->triangleCount(), b.triangles);
        EXPECT_EQ(objects[0].material.diffuseMap, brickTexture()); // the shared one, not a copy
        EXPECT_EQ(objects[0].world, glm::mat4(1.0f));
    }
}

TEST(LoadMesh, UnknownBuiltinIsAUsageErrorListingTheAcceptedOnes) {
    EXPECT_EQ(errorMessage([] { loadMesh("builtin:torus"); }, ExitCode::Usage),
              "MESH: unknown built-in 'builtin:torus' (accepted: teapot[:LEVEL], sphere[:LEVEL], cube, plane)");
}

TEST(LoadMesh, ObjFilesAreRecognisedWhateverTheCaseOfTheExtension) {
    std::filesystem::path dir =
        testing::writeFiles("mesh-loader-obj", {{"MODEL.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}});
    std::vector<Object> objects = loadMesh((dir / "MODEL.OBJ").string());
    ASSERT_EQ(objects.size(), 1u);
    EXPECT_EQ(objects[0].mesh->triangleCount(), 1u);
    EXPECT_EQ(objects[0].material.diffuseMap, nullptr); // files bring their own materials
}

TEST(LoadMesh, GltfGoesToTheGltfReaderAndUnknownFormatsAreInputErrors) {
    EXPECT_EQ(errorMessage([] { loadMesh("no-such-scene.gltf"); }, ExitCode::BadInput),
              "no-such-scene.gltf: cannot open: No such file or directory");
    EXPECT_EQ(errorMessage([] { loadMesh("no-such-scene.GLB"); }, ExitCode::BadInput),
              "no-such-scene.GLB: cannot open: No such file or directory");
    EXPECT_EQ(errorMessage([] { loadMesh("bunny.fbx"); }, ExitCode::BadInput),
              "bunny.fbx: unknown mesh format (accepted: .obj, .gltf, .glb, .ply, .stl, builtin:...)");
}

} // namespace
} // namespace phong

namespace phong {
namespace {

TEST(MeshLoaderLevels, BuiltinLevelSetsTheTessellation) {
    EXPECT_EQ(loadMesh("builtin:teapot:4").front().mesh->triangleCount(), 32u * 4 * 4 * 2);
    EXPECT_GT(loadMesh("builtin:sphere:100").front().mesh->triangleCount(),
              loadMesh("builtin:sphere").front().mesh->triangleCount());
}

TEST(MeshLoaderLevels, BadLevelIsAUsageError) {
    for (const char* spec :
         {"builtin:teapot:0", "builtin:teapot:x", "builtin:sphere:", "builtin:cube:3", "builtin:sphere:99999"}) {
        try {
            loadMesh(spec);
            ADD_FAILURE() << spec << " was accepted";
        } catch (const Error& e) {
            EXPECT_EQ(e.code(), ExitCode::Usage) << spec;
            EXPECT_NE(std::string(e.what()).find(spec), std::string::npos) << e.what();
        }
    }
}

} // namespace
} // namespace phong
