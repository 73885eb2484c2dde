// --msaa 4 on the soft back end: its AVX-512 paths (the rasterizer a quad's 16 samples per
// vector, the merge, listing and resolve, the fragment stage's quad list 4 quads at a time) give
// exactly the bytes of the paths without AVX-512 (SSE2 and AVX2), and differ from the 1× image.
#include "scene/assets.hpp"
#include "soft/fragment_stage.hpp"

#include <phong/renderer.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace phong {
namespace {

// A brick-mapped teapot on a plane, lit by a point light: partial quads of 2 to 4 triangles
// all over the teapot at this size, whole quads on the plane, and a size that is no multiple
// of a tile or a quad.
Scene teapotOnPlane() {
    Scene scene;
    scene.camera.eye = {4.0f, 14.0f, 9.0f};
    scene.camera.up = {0.0f, 0.0f, -1.0f};
    Object teapot;
    teapot.mesh = std::make_shared<Mesh>(makeTeapot(6));
    teapot.material.diffuseMap = brickTexture();
    teapot.material.specular = glm::vec3(0.6f);
    teapot.material.shininess = 20.0f;
    Object plane;
    plane.mesh = std::make_shared<Mesh>(makePlane(12.0f));
    plane.material.diffuseMap = teapot.material.diffuseMap;
    plane.world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -1.0f, 0.0f));
    scene.objects = {plane, teapot};
    scene.lights = {Light{}};
    scene.lights[0].type = LightType::Point;
    scene.lights[0].position = {2.0f, 6.0f, 3.0f};
    return scene;
}

TEST(SoftMsaa, Avx512AndAvx2ImagesAreByteIdentical) {
    if (!soft::avx512Available()) GTEST_SKIP() << "no AVX-512 on this CPU: the AVX2 paths run alone";
#if defined(__clang__)
    GTEST_SKIP() << "byte identity across SIMD widths is a property of the GCC build (soft_renderer_test.cpp)";
#endif
    const Scene scene = teapotOnPlane();
    for (Shading shading : {Shading::Fragment, Shading::Flat, Shading::Vertex}) {
        RenderOptions options;
        options.width = 203, options.height = 131, options.threads = 2, options.shading = shading;
        options.msaa = 4;
        const Image avx512 = makeSoftRenderer()->render(scene, options);
        soft::forceAvx2ForTesting(true);
        const Image avx2 = makeSoftRenderer()->render(scene, options);
        soft::forceAvx2ForTesting(false);
        ASSERT_EQ(avx512.pixels.size(), avx2.pixels.size());
        std::size_t differing = 0;
        for (std::size_t i = 0; i < avx512.pixels.size(); ++i) differing += avx512.pixels[i] != avx2.pixels[i];
        EXPECT_EQ(differing, 0u) << "shading " << int(shading);
        options.msaa = 1; // and 4× is not 1× under another name: its edges are blended
        EXPECT_NE(makeSoftRenderer()->render(scene, options).pixels, avx512.pixels);
    }
}

} // namespace
} // namespace phong
