// The scenes of quality_scenes.hpp.
#include "support/quality_scenes.hpp"

#include "scene/assets.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <memory>

namespace phong::testing {

namespace {

Object plainObject(Mesh mesh, glm::vec3 colour, glm::mat4 world = glm::mat4(1.0f)) {
    Object o;
    o.mesh = std::make_shared<const Mesh>(std::move(mesh));
    o.material.diffuse = colour;
    o.material.specular = glm::vec3(0.3f);
    o.material.shininess = 20.0f;
    o.world = world;
    return o;
}

Scene cubeOnPlane() {
    Scene scene;
    scene.objects.push_back(plainObject(makePlane(30.0f), glm::vec3(0.8f, 0.8f, 0.75f)));
    scene.objects.push_back(
        plainObject(makeCube(5.0f), glm::vec3(0.8f, 0.3f, 0.2f), glm::translate(glm::mat4(1.0f), glm::vec3(0, 5, 0))));
    scene.camera.eye = glm::vec3(30, 35, 45);
    scene.camera.at = glm::vec3(0, 2, 0);
    scene.camera.near = 5.0f;
    scene.camera.far = 200.0f;
    return scene;
}

} // namespace

Scene cubeOnPlaneUnderSun() {
    Scene scene = cubeOnPlane();
    scene.lights[0].direction = glm::vec3(-0.7f, 1.0f, 0.6f);
    return scene;
}

Scene cubeOnPlaneUnderSpot() {
    Scene scene = cubeOnPlane();
    Light spot;
    spot.type = LightType::Spot;
    spot.position = glm::vec3(-12, 35, -8);
    spot.spotDirection = glm::normalize(glm::vec3(12, -35, 8));
    spot.cosInner = std::cos(glm::radians(25.0f));
    spot.cosOuter = std::cos(glm::radians(35.0f));
    scene.lights = {spot};
    return scene;
}

Scene teapotSpoutShadow() {
    Scene scene;
    scene.objects = loadMesh("builtin:teapot");
    scene.lights[0].direction = glm::vec3(1.0f, 0.35f, 0.5f); // the spout points to +x
    return scene;
}

Scene planeUnderGrazingSun() {
    Scene scene;
    scene.objects.push_back(plainObject(makePlane(30.0f), glm::vec3(0.8f)));
    scene.lights[0].direction = glm::vec3(1.0f, std::tan(glm::radians(5.0f)), 0.2f);
    scene.camera.eye = glm::vec3(0, 30, 40);
    scene.camera.at = glm::vec3(0, 0, 0);
    return scene;
}

Scene thinTriangleFan() {
    Mesh fan;
    fan.name = "fan";
    constexpr int kSlices = 96;
    fan.positions.push_back(glm::vec3(0.0f));
    for (int i = 0; i < kSlices; ++i) {
        float a = 2.0f * 3.14159265f * float(i) / float(kSlices);
        fan.positions.push_back(glm::vec3(20.0f * std::cos(a), 20.0f * std::sin(a), 0.0f));
    }
    for (std::size_t i = 0; i < fan.positions.size(); ++i) fan.normals.push_back(glm::vec3(0, 0, 1));
    fan.uvs.assign(fan.positions.size(), glm::vec2(0.0f));
    for (int i = 0; i < kSlices; ++i)
        for (std::uint32_t v : {0u, std::uint32_t(1 + i), std::uint32_t(1 + (i + 1) % kSlices)})
            fan.indices.push_back(v);
    Scene scene;
    scene.objects.push_back(plainObject(std::move(fan), glm::vec3(0.9f, 0.7f, 0.3f)));
    scene.lights[0].direction = glm::vec3(0.3f, 0.4f, 1.0f);
    scene.camera.eye = glm::vec3(0, 0, 50);
    scene.camera.at = glm::vec3(0.0f);
    return scene;
}

Scene sharedEdgeGrid() {
    Mesh grid;
    grid.name = "grid";
    constexpr int kCells = 24;
    for (int j = 0; j <= kCells; ++j)
        for (int i = 0; i <= kCells; ++i) {
            grid.positions.push_back(glm::vec3(-24.0f + 2.0f * float(i), -24.0f + 2.0f * float(j), 0.0f));
            grid.normals.push_back(glm::vec3(0, 0, 1));
            grid.uvs.push_back(glm::vec2(0.0f));
        }
    for (int j = 0; j < kCells; ++j)
        for (int i = 0; i < kCells; ++i) {
            std::uint32_t a = std::uint32_t(j * (kCells + 1) + i), b = a + 1, c = a + kCells + 1, d = c + 1;
            for (std::uint32_t v : {a, b, d, a, d, c}) grid.indices.push_back(v);
        }
    Scene scene;
    glm::mat4 tilt = glm::rotate(glm::mat4(1.0f), glm::radians(23.0f), glm::vec3(0.3f, 0.2f, 1.0f));
    scene.objects.push_back(plainObject(std::move(grid), glm::vec3(0.6f), tilt));
    scene.camera.eye = glm::vec3(3, 2, 60);
    scene.camera.at = glm::vec3(0.0f);
    return scene;
}

RenderOptions quality(int width, int height, int msaa, bool shadows, Shading shading) {
    RenderOptions o;
    o.width = width;
    o.height = height;
    o.msaa = msaa;
    o.shadows = shadows;
    o.shading = shading;
    return o;
}

} // namespace phong::testing
