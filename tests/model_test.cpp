// The model's predictions, checked on rendered images from both back ends: the highlight
// lands where r·v = 1 says, texturing only reproduces the texture, lighting falls off away
// from the light.
#include "support/image_expect.hpp"
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace phong::testing {
namespace {

Renderer& backend(int i) { return i == 0 ? glRenderer() : softRenderer(); }
const char* backendName(int i) { return i == 0 ? "gl" : "soft"; }

// Where on a sphere of radius R at the origin r·v = 1: n bisects l and v (v depends on the
// point, so iterate to the fixed point).
glm::vec3 predictedHighlight(float radius, glm::vec3 l, glm::vec3 eye) {
    glm::vec3 n = glm::normalize(l);
    for (int i = 0; i < 50; ++i) n = glm::normalize(l + glm::normalize(eye - radius * n));
    return radius * n;
}

TEST(Model, SphereHighlightLandsWhereRDotVPredicts) {
    Scene scene = builtinScene("sphere");
    for (Object& o : scene.objects) {
        o.material.diffuseMap = whiteTexture();
        o.material.diffuse = glm::vec3(0.0f); // only the specular term is left
        o.material.ambient = glm::vec3(0.0f);
        o.material.shininess = 80.0f;
    }
    glm::vec3 l = glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f));
    scene.lights[0].direction = l;
    RenderOptions options;
    options.width = options.height = 200;
    float radius = glm::length(scene.objects[0].mesh->positions[0]);
    glm::vec3 p = predictedHighlight(radius, l, scene.camera.eye);
    glm::vec4 clip = scene.camera.projection(1.0f) * scene.camera.view() * glm::vec4(p, 1.0f);
    float px = (clip.x / clip.w + 1.0f) * 0.5f * 200.0f, py = (1.0f - clip.y / clip.w) * 0.5f * 200.0f;
    for (int b = 0; b < 2; ++b) {
        Image image = backend(b).render(scene, options);
        int bestX = 0, bestY = 0, best = -1;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                if (image.at(x, y)[0] > best) best = image.at(x, y)[0], bestX = x, bestY = y;
        EXPECT_GE(best, 250) << backendName(b);
        EXPECT_NEAR(bestX + 0.5f, px, 2.5f) << backendName(b);
        EXPECT_NEAR(bestY + 0.5f, py, 2.5f) << backendName(b);
    }
}

TEST(Model, TexturingOnlyReproducesTheTexture) {
    // A plane seen straight from above fills the frame; --shading none shows md unlit.
    Scene scene = builtinScene("plane");
    for (Object& o : scene.objects) o.material.diffuseMap = quadrantTexture(64);
    scene.camera.eye = glm::vec3(0, 40, 0);
    scene.camera.up = glm::vec3(0, 0, -1);
    scene.camera.fovy = 40.0f;
    RenderOptions options;
    options.width = options.height = 128;
    options.shading = Shading::None;
    for (int b = 0; b < 2; ++b) {
        Image image = backend(b).render(scene, options);
        // Quadrant centres: image top-left = texture top-left (uv t = 0 = first row).
        auto expectColour = [&](int x, int y, int r, int g, int bl) {
            const std::uint8_t* p = image.at(x, y);
            EXPECT_EQ(p[0], r) << backendName(b) << " at " << x << "," << y;
            EXPECT_EQ(p[1], g) << backendName(b) << " at " << x << "," << y;
            EXPECT_EQ(p[2], bl) << backendName(b) << " at " << x << "," << y;
        };
        expectColour(44, 44, 255, 0, 0);
        expectColour(84, 44, 0, 255, 0);
        expectColour(44, 84, 0, 0, 255);
        expectColour(84, 84, 255, 255, 255);
    }
}

TEST(Model, DiffuseFollowsLambertAcrossTheSphere) {
    // Light from straight above: at a visible point with normal n the colour is
    // 0.9·max(n·l, 0) + 0.04 (sd ⊗ md + sa ⊗ ma with md = white, no specular).
    Scene scene = builtinScene("sphere");
    for (Object& o : scene.objects) {
        o.material.diffuseMap = whiteTexture();
        o.material.specular = glm::vec3(0.0f);
    }
    scene.lights[0].direction = glm::vec3(0, 1, 0);
    RenderOptions options;
    options.width = options.height = 400;
    glm::mat4 viewProj = scene.camera.projection(1.0f) * scene.camera.view();
    float radius = glm::length(scene.objects[0].mesh->positions[0]);
    for (glm::vec3 n : {glm::normalize(glm::vec3(1, 1, 1)), glm::normalize(glm::vec3(1, 0.1f, 1))}) {
        glm::vec4 c = viewProj * glm::vec4(radius * n, 1.0f);
        int x = int((c.x / c.w + 1) * 200), y = int((1 - c.y / c.w) * 200);
        float expected = 255.0f * (0.9f * n.y + 0.04f);
        for (int b = 0; b < 2; ++b) {
            Image image = backend(b).render(scene, options);
            EXPECT_NEAR(image.at(x, y)[0], expected, 8.0f) << backendName(b) << " n.y " << n.y;
        }
    }
}

} // namespace
} // namespace phong::testing
