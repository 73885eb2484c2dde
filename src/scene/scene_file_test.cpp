// Tests of loadSceneFile: every part of the format read into the Scene, paths relative to the
// scene file, transforms composed T · R · S, the shipped example, and each schema violation
// with its JSON pointer (exit 3).

#include "image/png.hpp"
#include "scene/obj_test_files.hpp"
#include "scene/scene_file.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace phong {
namespace {

using testing::errorMessage;
using testing::writeFiles;

void expectNear(glm::vec3 a, glm::vec3 b) {
    EXPECT_NEAR(a.x, b.x, 1e-4f);
    EXPECT_NEAR(a.y, b.y, 1e-4f);
    EXPECT_NEAR(a.z, b.z, 1e-4f);
}

TEST(SceneFile, ReadsCameraLightsObjectsBackgroundAndSize) {
    std::filesystem::path dir = writeFiles(
        "scene-file-full",
        {{"scenes/s.json", R"({
  "size": "320x200", "background": [0, 0, 0.5],
  "camera": {"eye": [0, 0, 50], "at": [0, 0, 0], "up": [0, 1, 0], "fovy": 45, "near": 1, "far": 100},
  "lights": [{"type": "directional", "direction": [0, 1, 0], "diffuse": [1, 1, 1]},
             {"type": "point", "position": [1, 2, 3], "attenuation": [1, 0.1, 0.01]},
             {"type": "spot", "position": [0, 9, 0], "spotDirection": [0, -1, 0], "innerAngle": 20, "outerAngle": 30}],
  "objects": [
    {"mesh": "builtin:sphere:8", "transform": {"translate": [10, 0, 0], "rotate": [0, 0, 90], "scale": 2},
     "material": {"diffuse": [1, 0, 0], "shininess": 50, "texture": "../tex/t.png"}},
    {"mesh": "../meshes/tri.obj", "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,5,0,1]}
  ]})"},
         {"meshes/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}});
    std::filesystem::create_directories(dir / "tex");
    writePng(Image(2, 2), (dir / "tex" / "t.png").string());
    SceneFile f = loadSceneFile((dir / "scenes" / "s.json").string());
    EXPECT_EQ(f.size, glm::ivec2(320, 200));
    EXPECT_TRUE(f.hasCamera && f.hasLights && f.hasBackground);
    EXPECT_EQ(f.scene.background, glm::vec4(0, 0, 0.5f, 1));
    EXPECT_EQ(f.scene.camera.eye, glm::vec3(0, 0, 50));
    EXPECT_EQ(f.scene.camera.fovy, 45.0f);
    ASSERT_EQ(f.scene.lights.size(), 3u);
    EXPECT_EQ(f.scene.lights[1].type, LightType::Point);
    EXPECT_EQ(f.scene.lights[1].attenuation, glm::vec3(1, 0.1f, 0.01f));
    EXPECT_EQ(f.scene.lights[2].type, LightType::Spot);
    EXPECT_FLOAT_EQ(f.scene.lights[2].cosInner, std::cos(glm::radians(20.0f)));
    EXPECT_FLOAT_EQ(f.scene.lights[2].cosOuter, std::cos(glm::radians(30.0f)));
    ASSERT_EQ(f.scene.objects.size(), 2u);
    // Scale 2, then 90° about z, then translate: (1, 0, 0) → (2, 0, 0) → (0, 2, 0) → (10, 2, 0).
    expectNear(glm::vec3(f.scene.objects[0].world * glm::vec4(1, 0, 0, 1)), {10, 2, 0});
    EXPECT_EQ(f.scene.objects[0].material.diffuse, glm::vec3(1, 0, 0));
    EXPECT_EQ(f.scene.objects[0].material.shininess, 50.0f);
    ASSERT_NE(f.scene.objects[0].material.diffuseMap, nullptr);
    EXPECT_EQ(f.scene.objects[0].material.diffuseMap->width(), 2);
    EXPECT_EQ(f.scene.objects[1].world[3], glm::vec4(0, 5, 0, 1));
}

TEST(SceneFile, PartsNotGivenKeepTheDefaults) {
    std::filesystem::path dir = writeFiles("scene-file-min", {{"s.json", R"({"objects": [{"mesh": "builtin:cube"}]})"}});
    SceneFile f = loadSceneFile((dir / "s.json").string());
    EXPECT_FALSE(f.size || f.hasCamera || f.hasLights || f.hasBackground);
    ASSERT_EQ(f.scene.lights.size(), 1u); // the sun
    EXPECT_EQ(f.scene.camera.eye, Camera{}.eye);
    EXPECT_EQ(f.scene.objects.at(0).world, glm::mat4(1.0f));
}

TEST(SceneFile, AxisAngleRotation) {
    std::filesystem::path dir = writeFiles(
        "scene-file-axis",
        {{"s.json", R"({"objects": [{"mesh": "builtin:cube", "transform": {"rotate": {"axis": [0, 1, 0], "angle": 90}}}]})"}});
    glm::mat4 world = loadSceneFile((dir / "s.json").string()).scene.objects.at(0).world;
    expectNear(glm::vec3(world * glm::vec4(1, 0, 0, 1)), {0, 0, -1});
}

TEST(SceneFile, TheChapterExampleIsTheChaptersScene) {
    SceneFile f = loadSceneFile(PHONG_SOURCE_DIR "/examples/chapter.json");
    EXPECT_EQ(f.scene.camera.eye, glm::vec3(30, 30, 30));
    EXPECT_EQ(f.scene.camera.at, glm::vec3(0));
    EXPECT_EQ(f.scene.camera.fovy, 60.0f);
    EXPECT_EQ(f.scene.camera.near, 5.0f);
    EXPECT_EQ(f.scene.camera.far, 300.0f);
    ASSERT_EQ(f.scene.lights.size(), 1u);
    EXPECT_EQ(f.scene.lights[0].direction, glm::vec3(1, 1, 1));
    ASSERT_EQ(f.scene.objects.size(), 1u);
    EXPECT_EQ(f.scene.objects[0].mesh->triangleCount(), 2u * 32 * 16 * 16); // builtin:teapot
}

struct BadScene {
    const char* json;
    const char* what; // after "FILE: "
};

const BadScene kBadScenes[] = {
    {R"({"objects": [{"mesh": "builtin:cube", "material": {"shininess": "shiny"}}]})",
     "/objects/0/material/shininess: expected a number > 0"},
    {R"({"objects": [{"mesh": "builtin:cube"}, {"mesh": "builtin:cube"}, {"mesh": "builtin:cube", "material": {"shininess": 0}}]})",
     "/objects/2/material/shininess: expected a number > 0"},
    {R"({"objects": [{"mesh": "builtin:cube", "materal": {}}]})",
     "/objects/0/materal: unknown key (accepted: mesh, transform, matrix, material)"},
    {R"({"objects": [{"transform": {}}]})", "/objects/0: missing required key 'mesh'"},
    {R"({"objects": []})", "/objects: expected at least one object"},
    {R"({"camera": {"eye": [1, 2]}, "objects": [{"mesh": "builtin:cube"}]})", "/camera/eye: expected [X, Y, Z]"},
    {R"({"camera": {"fovy": 180}, "objects": [{"mesh": "builtin:cube"}]})", "/camera/fovy: expected degrees in (0, 180)"},
    {R"({"camera": {"near": 10, "far": 5}, "objects": [{"mesh": "builtin:cube"}]})", "/camera/far: far must be greater than near"},
    {R"({"lights": [{"type": "area"}], "objects": [{"mesh": "builtin:cube"}]})",
     "/lights/0/type: expected \"directional\", \"point\" or \"spot\""},
    {R"({"lights": [{"type": "point", "direction": [1, 1, 1]}], "objects": [{"mesh": "builtin:cube"}]})",
     "/lights/0/direction: unknown key (accepted: type, position, attenuation, diffuse, specular, ambient)"},
    {R"({"lights": [{"type": "spot", "innerAngle": 40, "outerAngle": 30}], "objects": [{"mesh": "builtin:cube"}]})",
     "/lights/0: innerAngle must be less than outerAngle"},
    {R"({"lights": [{"type": "directional", "diffuse": [1, -1, 1]}], "objects": [{"mesh": "builtin:cube"}]})",
     "/lights/0/diffuse: expected [R, G, B], each ≥ 0"},
    {R"({"size": "800by600", "objects": [{"mesh": "builtin:cube"}]})", "/size: expected \"WxH\" with W and H in 1..16384"},
    {R"({"background": [2, 0, 0], "objects": [{"mesh": "builtin:cube"}]})",
     "/background: expected [R, G, B] or [R, G, B, A], each in [0, 1]"},
    {R"({"objects": [{"mesh": "builtin:cube", "matrix": [1, 0, 0]}]})", "/objects/0/matrix: expected 16 numbers"},
    {R"({"objects": [{"mesh": "builtin:cube", "matrix": [], "transform": {}}]})", "/objects/0: give either transform or matrix, not both"},
    {R"({"objects": [{"mesh": "builtin:cube", "transform": {"scale": 0}}]})",
     "/objects/0/transform/scale: expected a number or [X, Y, Z], none of them 0"},
    {R"({"objects": [{"mesh": "builtin:teapot:0"}]})", "/objects/0/mesh: 'builtin:teapot:0': tessellation level must be 1..256"},
    {R"({"objects": [{"mesh": 3}]})", "/objects/0/mesh: expected a string"},
    {R"({"objcts": []})",
     "/objcts: unknown key (accepted: $schema, size, background, camera, lights, objects, msaa, shadows, shadowSize)"},
    {R"([1, 2])", "expected an object"},
};

TEST(SceneFileErrors, EachViolationNamesItsJsonPointer) {
    std::filesystem::path dir = testing::freshTempDir("scene-file-errors");
    std::string path = (dir / "s.json").string();
    for (const BadScene& bad : kBadScenes) {
        SCOPED_TRACE(bad.json);
        testing::writeText(path, bad.json);
        EXPECT_EQ(errorMessage([&] { loadSceneFile(path); }, ExitCode::BadInput), path + ": " + bad.what);
    }
}

TEST(SceneFileErrors, MissingFilesAndBadJson) {
    std::filesystem::path dir = writeFiles("scene-file-missing", {{"s.json", R"({"objects": [{"mesh": "gone.obj"}]})"},
                                                                  {"t.json", "{\n\"objects\": [,]}"}});
    EXPECT_EQ(errorMessage([&] { loadSceneFile((dir / "none.json").string()); }, ExitCode::BadInput),
              (dir / "none.json").string() + ": cannot open: No such file or directory");
    EXPECT_EQ(errorMessage([&] { loadSceneFile((dir / "s.json").string()); }, ExitCode::BadInput),
              (dir / "gone.obj").string() + ": cannot open: No such file or directory");
    std::string message = errorMessage([&] { loadSceneFile((dir / "t.json").string()); }, ExitCode::BadInput);
    EXPECT_EQ(message.substr(0, (dir / "t.json").string().size() + 17), (dir / "t.json").string() + ":2: invalid JSON:");
}

// nlohmann reports a number beyond a double's range (1e412) as out_of_range, not parse_error:
// found by fuzz_scene (fuzz/corpus/scene/number-overflow-406.json), once a std::terminate.
TEST(SceneFileErrors, NumberBeyondADoubleIsBadInput) {
    std::filesystem::path dir = writeFiles("scene-file-huge-number", {{"h.json", R"({"camera": {"eye": [1e412, 0, 0]}})"}});
    EXPECT_EQ(errorMessage([&] { loadSceneFile((dir / "h.json").string()); }, ExitCode::BadInput),
              (dir / "h.json").string() + ": invalid JSON: a number is out of range");
}

} // namespace
} // namespace phong
