// Scene: what one frame draws — objects (mesh + material + world matrix), lights, camera.
#pragma once

#include <phong/camera.hpp>
#include <phong/light.hpp>
#include <phong/material.hpp>
#include <phong/mesh.hpp>

#include <glm/glm.hpp>

#include <memory>
#include <vector>

namespace phong {

struct Object {
    std::shared_ptr<const Mesh> mesh;
    Material material;
    glm::mat4 world{1.0f}; // worldMat; the normal matrix is its mat3's inverse transpose
};

struct Scene {
    std::vector<Object> objects;
    std::vector<Light> lights{Light{}}; // the sun of the chapter by default
    Camera camera;
    glm::vec4 background{0.1f, 0.1f, 0.1f, 1.0f};
};

} // namespace phong
