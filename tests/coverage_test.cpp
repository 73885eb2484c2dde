// Rasterization conformance against gl (after Khronos CTS and piglit): for random triangles
// that need no clipping, soft covers exactly the pixels llvmpipe covers — the same snapping to
// 8 sub-pixel bits, the same pixel centres and the same tie rule on edges.
#include "support/image_expect.hpp"
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <random>

namespace phong::testing {
namespace {

// One triangle in the z = 0 plane, seen from (0,0,50): unlit white on black (texturing only).
Scene triangleScene(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {a, b, c};
    mesh->normals = {glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), glm::vec3(0, 0, 1)};
    mesh->uvs = {glm::vec2(0), glm::vec2(0), glm::vec2(0)};
    mesh->indices = {0, 1, 2};
    Scene scene;
    Object object;
    object.mesh = mesh;
    object.material.diffuseMap = whiteTexture();
    scene.objects = {object};
    scene.camera.eye = glm::vec3(0, 0, 50);
    scene.camera.at = glm::vec3(0);
    scene.background = glm::vec4(0, 0, 0, 1);
    return scene;
}

int coverageDifferences(const Image& a, const Image& b) {
    int differences = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) differences += (a.at(x, y)[0] > 0) != (b.at(x, y)[0] > 0);
    return differences;
}

TEST(Coverage, RandomUnclippedTrianglesCoverExactlyWhatGlCovers) {
    std::mt19937 rng(20261213);
    // Inside the view at distance 50 with fovy 60: |y| < 50·tan 30° ≈ 28.9, |x| a little more.
    std::uniform_real_distribution<float> coordinate(-27.0f, 27.0f);
    RenderOptions options;
    options.width = 101; // odd sizes: quads and tiles do not line up with the image's edges
    options.height = 77;
    options.shading = Shading::None;
    int covered = 0;
    for (int i = 0; i < 60; ++i) {
        glm::vec3 a(coordinate(rng), coordinate(rng), 0), b(coordinate(rng), coordinate(rng), 0);
        // Every third triangle is a sliver or shares its corners with the pixel grid's ties.
        glm::vec3 c = i % 3 == 0 ? a + 0.02f * (b - a) + glm::vec3(0.3f, -0.2f, 0)
                                 : glm::vec3(coordinate(rng), coordinate(rng), 0);
        Scene scene = triangleScene(a, b, c);
        Image gl = glRenderer().render(scene, options);
        Image soft = softRenderer().render(scene, options);
        for (int y = 0; y < gl.height; ++y)
            for (int x = 0; x < gl.width; ++x) covered += gl.at(x, y)[0] > 0;
        EXPECT_EQ(coverageDifferences(soft, gl), 0) << "triangle " << i;
    }
    EXPECT_GT(covered, 10000); // the triangles did cover something
}

TEST(Coverage, SharedEdgesOfAFanAreCoveredOnceLikeGl) {
    // Eight triangles around one centre, drawn with depth LESS: the union must match gl's
    // pixel for pixel (a pixel on a shared edge is owned by exactly one of them on both).
    auto mesh = std::make_shared<Mesh>();
    glm::vec3 centre(1.37f, -2.11f, 0);
    mesh->positions.push_back(centre);
    for (int k = 0; k <= 8; ++k) {
        float angle = 0.3f + float(k) * 2.0f * 3.14159265f / 8.0f;
        mesh->positions.push_back(centre + 20.0f * glm::vec3(std::cos(angle), std::sin(angle), 0));
    }
    mesh->normals.assign(mesh->positions.size(), glm::vec3(0, 0, 1));
    mesh->uvs.assign(mesh->positions.size(), glm::vec2(0));
    for (std::uint32_t k = 1; k <= 8; ++k) mesh->indices.insert(mesh->indices.end(), {0, k, k + 1});
    Scene scene = triangleScene({}, {}, {});
    scene.objects[0].mesh = mesh;
    RenderOptions options;
    options.width = 96;
    options.height = 96;
    options.shading = Shading::None;
    EXPECT_EQ(coverageDifferences(softRenderer().render(scene, options), glRenderer().render(scene, options)), 0);
}

} // namespace
} // namespace phong::testing
