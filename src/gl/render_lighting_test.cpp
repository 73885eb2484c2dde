// The gl back end's colours against phong::shading (src/shading/phong.hpp) computed in the
// test for the same n, v, l: a directional light, a point light with attenuation, vertex vs
// fragment shading, flat shading's geometric normal and two-sided lighting.
#include "gl/gl_renderer.hpp"
#include "gl/test_scenes.hpp"
#include "shading/phong.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace phong::gl {
namespace {

using namespace phong::gl::testing;

// EXPECTs pixel (x, y) to be clamp(colour) within one LSB per channel, alpha 255.
void expectPixel(const Image& image, int x, int y, glm::vec3 colour) {
    const std::uint8_t* p = image.at(x, y);
    for (int c = 0; c < 3; ++c)
        EXPECT_LE(std::abs(int(p[c]) - int(shading::toUnorm8(colour[c]))), 1)
            << "pixel (" << x << "," << y << ") channel " << c << ": got " << int(p[c]) << ", expected "
            << int(shading::toUnorm8(colour[c])) << " (" << colour[c] << ")";
    EXPECT_EQ(p[3], 255);
}

shading::SurfaceColours coloursOf(const Material& m) {
    return {m.diffuse, m.specular, m.ambient, m.emissive, m.shininess};
}

Light sun(glm::vec3 toLight) {
    Light l;
    l.direction = toLight;
    return l;
}

TEST(GlLighting, DirectionalLightMatchesPhongTermsAtTheCentre) {
    auto plane = quad(12.0f);
    Light light = sun({0.3f, 0.5f, 1.0f});
    Scene scene = sceneWith(plane, {light});
    scene.objects[0].material.diffuse = {0.5f, 0.3f, 0.2f}; // dark enough that the highlight is not clamped
    scene.objects[0].material.specular = glm::vec3(0.4f);
    scene.objects[0].material.shininess = 8.0f;
    GlRenderer renderer;
    Image image = renderer.render(scene, smallImage());
    // (41, 16) is where r = 2n(n·l) − l points at the eye: the highlight.
    for (auto [x, y] : {std::pair{32, 32}, std::pair{41, 16}, std::pair{10, 50}}) {
        glm::vec3 p = pixelOnPlane(x, y);
        glm::vec3 v = quadView(*plane, scene.camera.eye, p);
        shading::Terms t = shading::phongTerms({0, 0, 1}, v, p, coloursOf(scene.objects[0].material), scene.lights);
        if (x == 41) {
            EXPECT_GT(t.specular.x, 0.3f) << "the test should look at a highlight";
        }
        expectPixel(image, x, y, t.colour());
    }
}

TEST(GlLighting, PointLightWithAttenuationMatchesPhongTerms) {
    auto plane = quad(12.0f);
    Light light;
    light.type = LightType::Point;
    light.position = {2.0f, -1.0f, 4.0f};
    light.attenuation = {0.5f, 0.1f, 0.02f};
    light.diffuse = glm::vec3(1.5f); // bright enough that attenuation is what keeps it below 1
    Scene scene = sceneWith(plane, {light});
    scene.objects[0].material.emissive = {0.05f, 0.0f, 0.1f};
    GlRenderer renderer;
    Image image = renderer.render(scene, smallImage());
    for (auto [x, y] : {std::pair{32, 32}, std::pair{45, 36}, std::pair{5, 5}}) {
        glm::vec3 p = pixelOnPlane(x, y);
        glm::vec3 v = quadView(*plane, scene.camera.eye, p);
        shading::Terms t = shading::phongTerms({0, 0, 1}, v, p, coloursOf(scene.objects[0].material), scene.lights);
        expectPixel(image, x, y, t.colour());
    }
    // Attenuation falls with distance: the pixel under the light is brighter than a corner.
    EXPECT_GT(image.at(45, 36)[0], image.at(5, 5)[0] + 20);
}

TEST(GlLighting, SpotLightIsDarkOutsideItsCone) {
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {0.0f, 0.0f, 5.0f};
    spot.spotDirection = {0.0f, 0.0f, -1.0f};
    spot.ambient = glm::vec3(0.0f);
    Scene scene = sceneWith(quad(12.0f), {spot});
    scene.objects[0].material.specular = glm::vec3(0.0f);
    GlRenderer renderer;
    Image image = renderer.render(scene, smallImage());
    glm::vec3 p = pixelOnPlane(32, 32);
    shading::Terms t = shading::phongTerms({0, 0, 1}, {0, 0, 1}, p, coloursOf(scene.objects[0].material), scene.lights);
    expectPixel(image, 32, 32, t.colour());
    expectPixel(image, 2, 2, glm::vec3(0.0f)); // ~70° off the axis, far outside cosOuter 0.8
}

TEST(GlLighting, VertexAndFragmentShadingAgreeOnAFlatPlaneWhenDiffuseIsConstant) {
    Scene scene = sceneWith(quad(12.0f), {sun({1.0f, 1.0f, 1.0f})});
    scene.objects[0].material.specular = glm::vec3(0.0f); // the only term that varies over the plane
    scene.objects[0].material.diffuse = {0.9f, 0.5f, 0.2f};
    GlRenderer renderer;
    Image fragment = renderer.render(scene, smallImage(Shading::Fragment));
    Image vertex = renderer.render(scene, smallImage(Shading::Vertex));
    ASSERT_EQ(fragment.pixels.size(), vertex.pixels.size());
    int worst = 0;
    for (std::size_t i = 0; i < fragment.pixels.size(); ++i)
        worst = std::max(worst, std::abs(int(fragment.pixels[i]) - int(vertex.pixels[i])));
    EXPECT_LE(worst, 1);
    glm::vec3 d = glm::max(glm::dot(glm::vec3(0, 0, 1), glm::normalize(glm::vec3(1.0f))), 0.0f) * glm::vec3(0.9f) *
                  scene.objects[0].material.diffuse;
    expectPixel(vertex, 32, 32, d + glm::vec3(0.2f * 0.2f));
}

TEST(GlLighting, FlatShadingUsesTheTrianglesGeometricNormalNotTheVertexNormals) {
    // A tilted triangle whose vertex normals point away from the light: only the geometric
    // normal lights it.
    glm::vec3 a{-9, -9, -2}, b{9, -9, 2}, c{0, 9, 0};
    Light light = sun({0.0f, 0.0f, 1.0f});
    Scene scene = sceneWith(triangle(a, b, c, {0, 0, -1}), {light});
    scene.objects[0].material.specular = glm::vec3(0.0f);
    GlRenderer renderer;
    Image flat = renderer.render(scene, smallImage(Shading::Flat));
    Image smooth = renderer.render(scene, smallImage(Shading::Fragment));
    glm::vec3 n = shading::flatNormal(a, b, c);
    shading::Terms t = shading::phongTerms(n, {0, 0, 1}, {}, coloursOf(scene.objects[0].material), scene.lights);
    expectPixel(flat, 32, 32, t.colour());
    expectPixel(smooth, 32, 32, glm::vec3(0.2f * 0.2f)); // n·l < 0: ambient only
}

TEST(GlLighting, TwoSidedFlipsTheNormalOfBackFaces) {
    // The quad wound clockwise as the camera sees it: a back face, normal away from the light.
    auto back = std::make_shared<Mesh>(*quad(12.0f));
    back->indices = {0, 2, 1, 0, 3, 2};
    back->normals.assign(4, glm::vec3(0, 0, -1));
    Scene scene = sceneWith(back, {sun({0.0f, 0.0f, 1.0f})});
    scene.objects[0].material.specular = glm::vec3(0.0f);
    GlRenderer renderer;
    RenderOptions options = smallImage();
    Image oneSided = renderer.render(scene, options);
    options.twoSided = true;
    Image twoSided = renderer.render(scene, options);
    options.shading = Shading::Vertex;
    Image twoSidedVertex = renderer.render(scene, options);
    expectPixel(oneSided, 32, 32, glm::vec3(0.04f));
    expectPixel(twoSided, 32, 32, glm::vec3(0.9f + 0.04f));
    expectPixel(twoSidedVertex, 32, 32, glm::vec3(0.9f + 0.04f));
}

} // namespace
} // namespace phong::gl
