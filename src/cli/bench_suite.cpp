// The suite's scenes (see bench_suite.hpp). Planes and grids face a camera on +z, so that
// their sizes on screen are known in pixels: a grid of `cell`-pixel squares over 80 % of the
// frame's width and height has triangles of cell²/2 pixels.
#include "cli/bench_suite.hpp"

#include "scene/assets.hpp"

#include <phong/error.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <functional>
#include <random>

namespace phong::cli {

namespace {

constexpr float kDistance = 100.0f; // the camera's distance to the plane z = 0

// The camera on +z looking at the origin; the plane z = 0 shows halfHeight() units above
// the centre.
Camera frontCamera() {
    Camera c;
    c.eye = {0.0f, 0.0f, kDistance};
    c.at = {0.0f, 0.0f, 0.0f};
    c.up = {0.0f, 1.0f, 0.0f};
    c.fovy = 60.0f;
    c.near = 1.0f;
    c.far = 1000.0f;
    return c;
}

float halfHeight(float distance = kDistance) { return distance * std::tan(glm::radians(30.0f)); }

// cols × rows squares (two counter-clockwise triangles each) over [−hw, hw] × [−hh, hh] at
// z, normal +z, uv from (0,0) to (uMax, vMax). Vertices in row order, as a mesh exporter writes.
Mesh grid(int cols, int rows, float hw, float hh, float uMax, float vMax, float z = 0.0f) {
    Mesh m;
    m.name = "suite:grid";
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i <= cols; ++i) {
            float s = float(i) / float(cols), t = float(j) / float(rows);
            m.positions.push_back({-hw + 2.0f * hw * s, -hh + 2.0f * hh * t, z});
            m.normals.push_back({0.0f, 0.0f, 1.0f});
            m.uvs.push_back({uMax * s, vMax * (1.0f - t)});
        }
    auto at = [cols](int i, int j) { return std::uint32_t(j * (cols + 1) + i); };
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i)
            m.indices.insert(m.indices.end(),
                             {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    return m;
}

Object objectOf(Mesh mesh, std::shared_ptr<const Texture> map) {
    Object o;
    o.mesh = std::make_shared<const Mesh>(std::move(mesh));
    o.material.diffuseMap = std::move(map);
    return o;
}

std::shared_ptr<const Texture> brick(int size) {
    return std::make_shared<const Texture>(
        Texture::fromImage(makeBrickImage(size), "suite:brick" + std::to_string(size)));
}

// A plane a little larger than the view: every pixel covered by its two triangles.
Scene fullFramePlane(int width, int height, std::shared_ptr<const Texture> map, float repeats) {
    Scene s;
    s.camera = frontCamera();
    float hh = halfHeight() * 1.05f, hw = hh * float(width) / float(height);
    s.objects.push_back(objectOf(grid(1, 1, hw, hh, repeats, repeats * hh / hw), std::move(map)));
    return s;
}

// Squares of `cell` pixels over 80 % of the frame in each direction.
Scene pixelGrid(int width, int height, float cell) {
    Scene s;
    s.camera = frontCamera();
    float hh = halfHeight() * 0.8f, hw = hh * float(width) / float(height);
    int cols = std::max(1, int(std::lround(0.8f * float(width) / cell)));
    int rows = std::max(1, int(std::lround(0.8f * float(height) / cell)));
    s.objects.push_back(objectOf(grid(cols, rows, hw, hh, 8.0f, 8.0f * hh / hw), brickTexture()));
    return s;
}

// `layers` full-frame planes, each covering the whole view at its depth, in a fixed random
// draw order (std::mt19937's sequence is the same on every platform; the shuffle is written
// out since std::shuffle's is not specified).
Scene overdraw(int width, int height, int layers) {
    Scene s;
    s.camera = frontCamera();
    std::vector<int> order(std::size_t(layers), 0);
    for (int k = 0; k < layers; ++k) order[std::size_t(k)] = k;
    std::mt19937 random(12);
    for (std::size_t k = order.size() - 1; k > 0; --k) std::swap(order[k], order[random() % (k + 1)]);
    Mesh all;
    all.name = "suite:layers";
    for (int k : order) {
        float z = -4.0f * float(k), hh = halfHeight(kDistance - z) * 1.05f, hw = hh * float(width) / float(height);
        Mesh layer = grid(1, 1, hw, hh, 4.0f, 4.0f * hh / hw, z);
        for (std::uint32_t& i : layer.indices) i += std::uint32_t(all.positions.size());
        all.positions.insert(all.positions.end(), layer.positions.begin(), layer.positions.end());
        all.normals.insert(all.normals.end(), layer.normals.begin(), layer.normals.end());
        all.uvs.insert(all.uvs.end(), layer.uvs.begin(), layer.uvs.end());
        all.indices.insert(all.indices.end(), layer.indices.begin(), layer.indices.end());
    }
    s.objects.push_back(objectOf(std::move(all), brickTexture()));
    return s;
}

Scene teapot() {
    Scene s;
    s.objects = loadMesh("builtin:teapot");
    return s;
}

Light pointLight(glm::vec3 position, glm::vec3 colour) {
    Light l;
    l.type = LightType::Point;
    l.position = position;
    l.diffuse = colour;
    l.specular = colour;
    l.ambient = glm::vec3(0.02f);
    l.attenuation = {1.0f, 0.0f, 0.0004f};
    return l;
}

// Three suns, three point lights and two spots in several colours around the teapot.
std::vector<Light> mixedLights() {
    std::vector<Light> lights;
    for (glm::vec3 d : {glm::vec3(1, 1, 1), glm::vec3(-1, 0.5f, 0.2f), glm::vec3(0.2f, -1, 0.5f)}) {
        Light sun;
        sun.direction = d;
        sun.diffuse = sun.specular = glm::vec3(0.3f);
        sun.ambient = glm::vec3(0.05f);
        lights.push_back(sun);
    }
    lights.push_back(pointLight({25, 10, 0}, {0.8f, 0.3f, 0.2f}));
    lights.push_back(pointLight({0, 10, 25}, {0.2f, 0.8f, 0.3f}));
    lights.push_back(pointLight({-20, 20, -20}, {0.2f, 0.3f, 0.8f}));
    for (glm::vec3 p : {glm::vec3(0, 40, 0), glm::vec3(30, 5, 30)}) {
        Light spot = pointLight(p, glm::vec3(0.7f));
        spot.type = LightType::Spot;
        spot.spotDirection = -p;
        spot.cosInner = 0.97f;
        spot.cosOuter = 0.9f;
        lights.push_back(spot);
    }
    return lights;
}

// A grey specular map (bright mortar lines, dull bricks) and a dim emissive map, both from
// the brick pattern, on the teapot.
Scene teapotWithMaps() {
    Scene s = teapot();
    Image grey = makeBrickImage(256), glow = makeBrickImage(256);
    for (std::size_t i = 0; i < grey.pixels.size(); i += 4) {
        std::uint8_t g = std::uint8_t(255 - grey.pixels[i + 1]);
        grey.pixels[i] = grey.pixels[i + 1] = grey.pixels[i + 2] = g;
    }
    Material& m = s.objects[0].material;
    m.specularMap = std::make_shared<const Texture>(Texture::fromImage(std::move(grey), "suite:specular"));
    m.emissiveMap = std::make_shared<const Texture>(Texture::fromImage(std::move(glow), "suite:emissive"));
    m.emissive = glm::vec3(0.3f);
    return s;
}

Scene sphere() {
    Scene s;
    s.objects = loadMesh("builtin:sphere:500");
    s.camera.eye = {14.0f, 14.0f, 14.0f};
    return s;
}

struct Entry {
    const char* name;
    const char* what;
    std::function<Scene(int width, int height)> build;
    Shading shading = Shading::Fragment;
    SpecularModel specular = SpecularModel::Phong;
};

const std::vector<Entry>& entries() {
    static const std::vector<Entry> table = {
        {"plane-magnified", "2 triangles over the frame, a 64x64 map magnified, per-fragment lighting",
         [](int w, int h) { return fullFramePlane(w, h, brick(64), 1.0f); }},
        {"plane-minified", "2 triangles over the frame, a 512x512 map tiled 24x (trilinear), texturing only",
         [](int w, int h) { return fullFramePlane(w, h, brickTexture(), 24.0f); }, Shading::None},
        {"triangles-20px", "~20-pixel triangles over 80 % of the frame",
         [](int w, int h) { return pixelGrid(w, h, 6.32f); }},
        {"triangles-1px", "~1-pixel triangles over 80 % of the frame",
         [](int w, int h) { return pixelGrid(w, h, 1.41f); }},
        {"overdraw-12", "12 full-frame layers in random depth order", [](int w, int h) { return overdraw(w, h, 12); }},
        {"teapot", "the chapter's teapot and sun, per-fragment lighting", [](int, int) { return teapot(); }},
        {"teapot-vertex", "the teapot, per-vertex lighting", [](int, int) { return teapot(); }, Shading::Vertex},
        {"teapot-none", "the teapot, texturing only", [](int, int) { return teapot(); }, Shading::None},
        {"teapot-flat", "the teapot, flat shading", [](int, int) { return teapot(); }, Shading::Flat},
        {"lights-8", "the teapot under 3 directional, 3 point and 2 spot lights",
         [](int, int) {
             Scene s = teapot();
             s.lights = mixedLights();
             return s;
         }},
        {"blinn", "the teapot, Blinn-Phong specular", [](int, int) { return teapot(); }, Shading::Fragment,
         SpecularModel::Blinn},
        {"maps", "the teapot with specular and emissive maps", [](int, int) { return teapotWithMaps(); }},
        {"sphere-1m", "builtin:sphere:500 (1M triangles), eye 14,14,14", [](int, int) { return sphere(); }},
    };
    return table;
}

} // namespace

std::vector<std::string> suiteSceneNames() {
    std::vector<std::string> names;
    for (const Entry& e : entries()) names.push_back(e.name);
    return names;
}

SuiteScene makeSuiteScene(const std::string& name, int width, int height) {
    for (const Entry& e : entries()) {
        if (name != e.name) continue;
        SuiteScene s{e.name, e.what, e.build(width, height), {}};
        s.options.width = width;
        s.options.height = height;
        s.options.shading = e.shading;
        s.options.specular = e.specular;
        return s;
    }
    throw usageError("--suite: unknown scene '" + name + "'");
}

} // namespace phong::cli
