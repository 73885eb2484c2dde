// The lights issue's options in the soft back end: Blinn-Phong specular, specular and emissive
// maps, and the limit of kMaxLights lights — each checked against phong.hpp or against an
// equivalent scene without the feature.
#include "shading/light_block.hpp"
#include "shading/phong.hpp"

#include <phong/error.hpp>
#include <phong/renderer.hpp>

#include <gtest/gtest.h>

namespace phong {
namespace {

constexpr int kSize = 101; // odd: pixel 50's centre is the image centre, the plane's origin

// The plane y = 0 (half size 20) seen from straight above: eye (0, 30, 0), looking down −y.
Scene topDownPlane() {
    Scene scene;
    scene.camera.eye = {0.0f, 30.0f, 0.0f};
    scene.camera.up = {0.0f, 0.0f, -1.0f};
    Object plane;
    plane.mesh = std::make_shared<Mesh>(makePlane(20.0f));
    scene.objects = {plane};
    return scene;
}

Image render(const Scene& scene, SpecularModel specular = SpecularModel::Phong, Shading shading = Shading::Fragment) {
    RenderOptions options;
    options.width = options.height = kSize;
    options.threads = 2;
    options.specular = specular;
    options.shading = shading;
    return makeSoftRenderer()->render(scene, options);
}

// A uniform 8×8 map: bilinear filtering of equal texels returns that texel exactly.
std::shared_ptr<const Texture> uniformMap(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    Image img(8, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            std::uint8_t* p = img.at(x, y);
            p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
        }
    return std::make_shared<Texture>(Texture::fromImage(std::move(img), "uniform"));
}

int pixelsBrighterThan(const Image& img, int red) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) n += img.at(x, y)[0] > red;
    return n;
}

// Only the specular term shows: md = ma = 0.
Scene specularOnlyPlane(float shininess) {
    Scene scene = topDownPlane();
    Material& m = scene.objects[0].material;
    m.diffuse = m.ambient = glm::vec3(0.0f);
    m.shininess = shininess;
    scene.lights[0].direction = {0.0f, 1.0f, 0.0f};
    return scene;
}

TEST(LightingOptions, BlinnHighlightIsWiderThanPhongsAtEqualShininess) {
    Scene scene = specularOnlyPlane(20.0f);
    int phong = pixelsBrighterThan(render(scene, SpecularModel::Phong), 128);
    int blinn = pixelsBrighterThan(render(scene, SpecularModel::Blinn), 128);
    EXPECT_GT(phong, 0);
    EXPECT_GT(blinn, 2 * phong); // n·h = cos(θ/2): about 4× the area at this sh
}

TEST(LightingOptions, BlinnCentreValueIsBlinnFactor) {
    Scene scene = topDownPlane();
    scene.lights[0].direction = {1.0f, 1.0f, 0.0f}; // off the view axis: r·v ≠ n·h
    scene.objects[0].material.shininess = 8.0f;
    scene.objects[0].material.diffuse = glm::vec3(0.3f); // keeps the sum below 1: nothing clamps
    Image img = render(scene, SpecularModel::Blinn);
    const Material& mat = scene.objects[0].material;
    shading::SurfaceColours m{mat.diffuse, mat.specular, mat.ambient, mat.emissive, mat.shininess, true};
    const glm::vec3 n{0, 1, 0}, v{0, 1, 0};
    glm::vec3 want = shading::phongTerms(n, v, glm::vec3(0.0f), m, scene.lights).colour();
    m.blinn = false;
    glm::vec3 phong = shading::phongTerms(n, v, glm::vec3(0.0f), m, scene.lights).colour();
    ASSERT_GT(shading::toUnorm8(want.x) - shading::toUnorm8(phong.x), 20) << "the two models must differ here";
    const std::uint8_t* p = img.at(kSize / 2, kSize / 2);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], shading::toUnorm8(want[c]), 1) << "channel " << c;
}

TEST(LightingOptions, VertexShadingUsesBlinnToo) {
    Scene scene = specularOnlyPlane(20.0f);
    scene.objects[0].mesh = std::make_shared<Mesh>(makeSphere(12.0f, 32, 64)); // vertices to light
    EXPECT_NE(render(scene, SpecularModel::Phong, Shading::Vertex).pixels,
              render(scene, SpecularModel::Blinn, Shading::Vertex).pixels);
}

TEST(LightingOptions, BlackSpecularMapRemovesTheHighlight) {
    Scene lit = specularOnlyPlane(5.0f);
    ASSERT_GT(pixelsBrighterThan(render(lit), 128), 0);
    Scene mapped = lit;
    mapped.objects[0].material.specularMap = uniformMap(0, 0, 0);
    Scene none = lit;
    none.objects[0].material.specular = glm::vec3(0.0f);
    EXPECT_EQ(render(mapped).pixels, render(none).pixels);
}

TEST(LightingOptions, EmissiveMapTimesEmissiveIsTheEmissiveColour) {
    Scene mapped = topDownPlane();
    mapped.objects[0].material.emissiveMap = uniformMap(255, 128, 0);
    mapped.objects[0].material.emissive = glm::vec3(0.1f, 0.2f, 0.3f);
    mapped.objects[0].material.diffuse = glm::vec3(0.5f); // room below 1 for the emissive colour
    Scene constant = mapped;
    constant.objects[0].material.emissiveMap = nullptr;
    const float inv255 = float(1.0 / 255.0); // the sampler's unorm8 → float scale
    constant.objects[0].material.emissive = glm::vec3(255.0f * inv255, 128.0f * inv255, 0.0f) * glm::vec3(0.1f, 0.2f, 0.3f);
    Image withMap = render(mapped);
    EXPECT_EQ(withMap.pixels, render(constant).pixels);
    Scene dark = mapped;
    dark.objects[0].material.emissiveMap = nullptr;
    dark.objects[0].material.emissive = glm::vec3(0.0f);
    EXPECT_GT(withMap.at(5, 5)[0], render(dark).at(5, 5)[0]); // the map's colour was added
}

TEST(LightingOptions, VertexAndNoneShadingIgnoreSpecularAndEmissiveMaps) {
    Scene plain = specularOnlyPlane(5.0f);
    Scene mapped = plain;
    mapped.objects[0].material.specularMap = uniformMap(0, 0, 0);
    mapped.objects[0].material.emissiveMap = uniformMap(255, 255, 255);
    mapped.objects[0].material.emissive = glm::vec3(0.5f);
    plain.objects[0].material.emissive = glm::vec3(0.5f); // vertex lighting keeps the factor itself
    for (Shading shading : {Shading::Vertex, Shading::None})
        EXPECT_EQ(render(mapped, SpecularModel::Phong, shading).pixels, render(plain, SpecularModel::Phong, shading).pixels);
}

TEST(LightingOptions, MoreLightsThanOneDrawSumsIsABackendError) {
    Scene scene = topDownPlane();
    scene.lights.assign(std::size_t(shading::kMaxLights), Light{});
    EXPECT_NO_THROW(render(scene));
    scene.lights.push_back(Light{});
    try {
        render(scene);
        FAIL() << "9 lights rendered";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::Backend);
        EXPECT_NE(std::string(e.what()).find("at most 8"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace phong
