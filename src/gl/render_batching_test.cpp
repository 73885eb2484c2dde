// Batched drawing (gl_renderer.cpp): objects sorted by program and texture set, maps bound and
// material uniforms set only when they change. Each object must still be drawn with its own
// maps and factors, whatever the scene order: small quads side by side, alternating maps and
// repeating factors, checked pixel by pixel and against the same scene in reverse order.
#include "gl/gl_renderer.hpp"
#include "gl/test_scenes.hpp"
#include "shading/phong.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cstdlib>

namespace phong::gl {
namespace {

using namespace phong::gl::testing;

std::shared_ptr<const Texture> solid(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    std::vector<std::uint8_t> rgba;
    for (int i = 0; i < 4; ++i) rgba.insert(rgba.end(), {r, g, b, 255});
    return texture(2, 2, rgba, Filter::Bilinear); // level 0 alone is sampled
}

constexpr float kXs[5] = {-8.0f, -4.0f, 0.0f, 4.0f, 8.0f}; // quad centres, half-width 1.5
int pixelOf(float x) { return int((x + kEyeDistance) / (2.0f * kEyeDistance) * float(kSize)); }

// Five quads whose maps alternate A, B, A, B, A; objects 0 and 2 share their factors.
Scene alternating(const std::shared_ptr<const Texture>& a, const std::shared_ptr<const Texture>& b) {
    const glm::vec3 factors[5] = {{1, 1, 1}, {0.5f, 1, 1}, {1, 1, 1}, {1, 0.5f, 0.5f}, {0.25f, 0.5f, 1}};
    Scene s = sceneWith(quad(1.5f), {});
    Object prototype = s.objects[0];
    s.objects.clear();
    for (int i = 0; i < 5; ++i) {
        Object o = prototype;
        o.world = glm::translate(glm::mat4(1.0f), {kXs[i], 0.0f, 0.0f});
        bool first = i % 2 == 0;
        o.material.diffuseMap = first ? a : b;
        o.material.emissiveMap = first ? b : a;
        o.material.diffuse = factors[i];
        o.material.emissive = factors[4 - i];
        s.objects.push_back(o);
    }
    return s;
}

glm::vec3 texel(const Texture& t) {
    const std::uint8_t* p = t.levels[0].at(0, 0);
    return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

void expectColour(const Image& image, int x, int y, glm::vec3 colour, int object) {
    for (int c = 0; c < 3; ++c)
        EXPECT_LE(std::abs(int(image.at(x, y)[c]) - int(shading::toUnorm8(colour[c]))), 1)
            << "object " << object << " channel " << c;
}

TEST(GlBatching, EachObjectKeepsItsOwnMapsAndFactors) {
    auto a = solid(100, 50, 20), b = solid(10, 110, 80);
    Scene scene = alternating(a, b);
    Light front; // n·l = 1, nothing else: Fragment shading shows md + me
    front.direction = {0.0f, 0.0f, 1.0f};
    front.diffuse = glm::vec3(1.0f);
    front.specular = front.ambient = glm::vec3(0.0f);
    scene.lights = {front};
    GlRenderer renderer; // fresh: Fragment's first frame uploads every map, three units at once
    Image fragment = renderer.render(scene, smallImage(Shading::Fragment));
    Image none = renderer.render(scene, smallImage(Shading::None));
    for (int i = 0; i < 5; ++i) {
        const Material& m = scene.objects[std::size_t(i)].material;
        glm::vec3 md = texel(*m.diffuseMap) * m.diffuse, me = texel(*m.emissiveMap) * m.emissive;
        expectColour(fragment, pixelOf(kXs[i]), kSize / 2, md + me, i);
        expectColour(none, pixelOf(kXs[i]), kSize / 2, md, i);
    }
}

TEST(GlBatching, SceneOrderDoesNotChangeTheFrame) {
    Scene scene = alternating(solid(200, 100, 40), solid(20, 220, 160));
    scene.objects[1].material.specularMap = solid(90, 90, 90);
    Scene reversed = scene;
    std::reverse(reversed.objects.begin(), reversed.objects.end());
    GlRenderer renderer;
    for (Shading mode : {Shading::Fragment, Shading::Vertex, Shading::Flat}) {
        Image forward = renderer.render(scene, smallImage(mode));
        Image backward = renderer.render(reversed, smallImage(mode));
        EXPECT_EQ(forward.pixels, backward.pixels) << "mode " << int(mode);
    }
}

} // namespace
} // namespace phong::gl
