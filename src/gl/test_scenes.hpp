// Test support for the gl back end's tests: tiny hand-built scenes (a quad facing the camera,
// single triangles, solid and 2x2 textures) and the world position and interpolated view
// vector at a pixel, so that expected colours can be computed with phong::shading.
#pragma once

#include <phong/scene.hpp>

#include <glm/glm.hpp>

#include <memory>
#include <vector>

namespace phong::gl::testing {

inline constexpr int kSize = 64; // test images are kSize × kSize
inline constexpr float kEyeDistance = 10.0f;

// Looking down −z from (0,0,kEyeDistance) with fovy 90°: at z = 0 the view spans
// [−kEyeDistance, kEyeDistance] in x and y.
inline Camera facingCamera() {
    Camera c;
    c.eye = {0.0f, 0.0f, kEyeDistance};
    c.at = {0.0f, 0.0f, 0.0f};
    c.up = {0.0f, 1.0f, 0.0f};
    c.fovy = 90.0f;
    c.near = 1.0f;
    c.far = 100.0f;
    return c;
}

// A square in the plane z, normal +z, counter-clockwise seen from +z (front face toward the
// camera). uv t = 0 is its top edge (y = +half), as mesh.hpp's convention wants for the
// texture's first row to appear at the top.
inline std::shared_ptr<const Mesh> quad(float half, float z = 0.0f) {
    auto m = std::make_shared<Mesh>();
    m->positions = {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
    m->normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
    m->uvs = {{0.0f, 1.0f}, {1.0f, 1.0f}, {1.0f, 0.0f}, {0.0f, 0.0f}};
    m->indices = {0, 1, 2, 0, 2, 3};
    m->name = "test quad";
    return m;
}

// One triangle through the given corners, in that order, all normals `normal`.
inline std::shared_ptr<const Mesh> triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 normal) {
    auto m = std::make_shared<Mesh>();
    m->positions = {a, b, c};
    m->normals.assign(3, normal);
    m->uvs.assign(3, glm::vec2(0.0f));
    m->indices = {0, 1, 2};
    m->name = "test triangle";
    return m;
}

// A texture of the given RGBA8 texels (row 0 first) with its mip chain down to 1x1, made
// by hand (the box average; the tests sample level 0 only).
inline std::shared_ptr<const Texture> texture(int w, int h, const std::vector<std::uint8_t>& rgba, Filter filter) {
    auto t = std::make_shared<Texture>();
    Image base(w, h);
    base.pixels = rgba;
    t->levels.push_back(base);
    while (w > 1 || h > 1) {
        w = std::max(1, w / 2);
        h = std::max(1, h / 2);
        Image next(w, h);
        std::fill(next.pixels.begin(), next.pixels.end(), std::uint8_t{128});
        t->levels.push_back(next);
    }
    t->filter = filter;
    t->wrap = Wrap::ClampToEdge;
    t->name = "test texture";
    return t;
}

// Where the centre of image pixel (x, y) (row 0 = top) meets the plane z = 0 under facingCamera().
inline glm::vec3 pixelOnPlane(int x, int y) {
    float ndcX = (float(x) + 0.5f) / float(kSize) * 2.0f - 1.0f;
    float ndcY = 1.0f - (float(y) + 0.5f) / float(kSize) * 2.0f;
    return {ndcX * kEyeDistance, ndcY * kEyeDistance, 0.0f};
}

// v at a point p of triangle (a, b, c) in the plane z = 0 as the pipeline makes it: the
// vertex shader's normalize(eye − corner), interpolated (perspective-correctly, which on a
// plane is affine in world space), then re-normalized by the fragment shader.
inline glm::vec3 interpolatedView(glm::vec3 eye, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 p) {
    auto cross2 = [](glm::vec3 u, glm::vec3 w) { return u.x * w.y - u.y * w.x; };
    float area = cross2(b - a, c - a);
    float wb = cross2(p - a, c - a) / area;
    float wc = cross2(b - a, p - a) / area;
    float wa = 1.0f - wb - wc;
    glm::vec3 v = wa * glm::normalize(eye - a) + wb * glm::normalize(eye - b) + wc * glm::normalize(eye - c);
    return glm::normalize(v);
}

// The quad's triangle that holds p: (0,1,2) below the diagonal y = x, else (0,2,3).
inline glm::vec3 quadView(const Mesh& q, glm::vec3 eye, glm::vec3 p) {
    const auto& v = q.positions;
    return p.y <= p.x ? interpolatedView(eye, v[0], v[1], v[2], p) : interpolatedView(eye, v[0], v[2], v[3], p);
}

inline Scene sceneWith(std::shared_ptr<const Mesh> mesh, std::vector<Light> lights) {
    Scene s;
    s.camera = facingCamera();
    s.lights = std::move(lights);
    Object o;
    o.mesh = std::move(mesh);
    s.objects.push_back(o);
    return s;
}

inline RenderOptions smallImage(Shading shading = Shading::Fragment) {
    RenderOptions o;
    o.width = kSize;
    o.height = kSize;
    o.shading = shading;
    return o;
}

} // namespace phong::gl::testing
