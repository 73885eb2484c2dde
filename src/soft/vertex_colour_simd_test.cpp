// Vertex colours and per-material sidedness in the soft back end's three builds of the
// fragment shader: the AVX-512 build gives exactly the AVX2 build's bytes, and SSE2 stays
// within 1 LSB of AVX2 (fragment_shader.hpp's v_colour and ObjectShading::twoSided).
#include "scene/assets.hpp"
#include "soft/fragment_stage.hpp"

#include <phong/renderer.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cstdlib>

namespace phong {
namespace {

// A coloured teapot (its normals as colours: every pixel's colour differs) over a brick
// plane seen from below, whose material is doubleSided; back faces are culled.
Scene colouredScene() {
    Scene scene;
    scene.camera.eye = {4.0f, 14.0f, 9.0f};
    auto teapot = std::make_shared<Mesh>(makeTeapot(6));
    for (const glm::vec3& n : teapot->normals) teapot->colours.push_back(glm::abs(n));
    Object pot;
    pot.mesh = teapot;
    pot.material.diffuseMap = brickTexture();
    Object plane;
    plane.mesh = std::make_shared<Mesh>(makePlane(12.0f));
    plane.material.diffuseMap = pot.material.diffuseMap;
    plane.material.doubleSided = true;
    plane.world = glm::translate(glm::rotate(glm::mat4(1.0f), 3.1416f, glm::vec3(1, 0, 0)), glm::vec3(0, 1, 0));
    scene.objects = {plane, pot};
    return scene;
}

RenderOptions optionsFor(Shading shading) {
    RenderOptions o;
    o.width = 256, o.height = 192, o.threads = 2, o.shading = shading, o.cull = Cull::Back;
    return o;
}

TEST(SoftVertexColours, Avx512AndAvx2AreByteIdenticalAndSse2IsWithinOneLsb) {
    if (!soft::avx2Available()) GTEST_SKIP() << "no AVX2 + FMA on this CPU";
    const Scene scene = colouredScene();
    for (Shading shading : {Shading::Fragment, Shading::Vertex, Shading::None, Shading::Flat}) {
        const RenderOptions o = optionsFor(shading);
        soft::forceAvx2ForTesting(true);
        const Image avx2 = makeSoftRenderer()->render(scene, o);
        soft::forceSse2ForTesting(true);
        const Image sse2 = makeSoftRenderer()->render(scene, o);
        soft::forceSse2ForTesting(false);
        soft::forceAvx2ForTesting(false);
        int far = 0;
        for (std::size_t i = 0; i < avx2.pixels.size(); ++i)
            far += std::abs(int(avx2.pixels[i]) - int(sse2.pixels[i])) > 1;
        EXPECT_EQ(far, 0) << int(shading);
#if !defined(__clang__) // byte identity across SIMD widths is a property of the GCC build (soft_renderer_test.cpp)
        if (soft::avx512Available()) {
            EXPECT_EQ(makeSoftRenderer()->render(scene, o).pixels, avx2.pixels) << int(shading);
        }
#endif
    }
}

} // namespace
} // namespace phong
