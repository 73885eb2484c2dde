// The soft back end end to end: depth order, determinism across thread counts, the exact
// Phong value at a known pixel, odd image sizes, impossible requests, the SSE2 and AVX2
// fragment shaders side by side, and the AVX-512 paths against the AVX2 ones.
#include "scene/assets.hpp"
#include "shading/phong.hpp"
#include "soft/fragment_stage.hpp"

#include <phong/error.hpp>
#include <phong/renderer.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <immintrin.h>
#include <string>

namespace phong {
namespace {

// The plane y = 0 seen from straight above: eye (0, 30, 0), looking down −y.
Scene topDownScene() {
    Scene scene;
    scene.camera.eye = {0.0f, 30.0f, 0.0f};
    scene.camera.at = {0.0f, 0.0f, 0.0f};
    scene.camera.up = {0.0f, 0.0f, -1.0f};
    return scene;
}

Object planeObject(float half, float height, glm::vec3 colour) {
    Object o;
    o.mesh = std::make_shared<Mesh>(makePlane(half));
    o.material.diffuse = colour;
    o.world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, height, 0.0f));
    return o;
}

Image render(const Scene& scene, int w, int h, int threads = 2, Shading shading = Shading::Fragment) {
    RenderOptions options;
    options.width = w;
    options.height = h;
    options.threads = threads;
    options.shading = shading;
    return makeSoftRenderer()->render(scene, options);
}

TEST(SoftRenderer, NearerTriangleWinsWhateverTheDrawOrder) {
    Scene a = topDownScene();
    a.objects = {planeObject(20.0f, 0.0f, {1, 0, 0}), planeObject(5.0f, 4.0f, {0, 1, 0})};
    for (Object& o : a.objects) o.material.specular = o.material.ambient = glm::vec3(0.0f); // diffuse only
    Scene b = a;
    std::swap(b.objects[0], b.objects[1]);
    Image ia = render(a, 65, 65), ib = render(b, 65, 65);
    EXPECT_EQ(ia.pixels, ib.pixels);
    const std::uint8_t* centre = ia.at(32, 32);
    EXPECT_EQ(centre[0], 0); // green plane in front: no red
    EXPECT_GT(centre[1], 100);
}

TEST(SoftRenderer, ImagesAreByteIdenticalForAnyThreadCount) {
    Scene scene;
    Object teapot;
    teapot.mesh = std::make_shared<Mesh>(makeTeapot(6));
    scene.objects = {teapot};
    for (Shading shading : {Shading::Fragment, Shading::Vertex, Shading::Flat}) {
        Image one = render(scene, 200, 150, 1, shading);
        for (int threads : {2, 3, 8})
            EXPECT_EQ(render(scene, 200, 150, threads, shading).pixels, one.pixels) << threads;
    }
}

// A renderer reuses its tile buffers from frame to frame, and a tile whose first triangle
// covers it is not cleared (rasterizer.hpp: startTileWithCoveringTriangle): frames drawn after
// other scenes — the teapot, the plane and two stacked planes, in turns — equal the same
// frames drawn by a new renderer.
TEST(SoftRenderer, FramesAfterOtherScenesEqualFirstFrames) {
    Scene plane = topDownScene(), stacked = topDownScene(), teapot;
    plane.objects = {planeObject(40.0f, 0.0f, {1, 1, 1})};
    stacked.objects = {planeObject(40.0f, 0.0f, {1, 0, 0}), planeObject(40.0f, 2.0f, {0, 1, 0}),
                       planeObject(40.0f, -2.0f, {0, 0, 1})};
    Object pot;
    pot.mesh = std::make_shared<Mesh>(makeTeapot(6));
    teapot.objects = {pot};
    RenderOptions options;
    options.width = 300, options.height = 200, options.threads = 2;
    const Scene* scenes[] = {&plane, &teapot, &stacked, &plane, &stacked, &teapot, &plane};
    std::unique_ptr<Renderer> reused = makeSoftRenderer();
    for (std::size_t k = 0; k < std::size(scenes); ++k) {
        const Image again = reused->render(*scenes[k], options);
        const Image first = makeSoftRenderer()->render(*scenes[k], options);
        ASSERT_EQ(again.pixels, first.pixels) << "frame " << k;
    }
}

TEST(SoftRenderer, LitPlaneCentreEqualsThePhongModel) {
    Scene scene = topDownScene();
    scene.objects = {planeObject(20.0f, 0.0f, {0.8f, 0.6f, 0.4f})};
    scene.objects[0].material.shininess = 5.0f;
    Image img = render(scene, 101, 101); // odd: pixel 50's centre is the image centre
    shading::SurfaceColours m{glm::vec3(0.8f, 0.6f, 0.4f), glm::vec3(1.0f), glm::vec3(0.2f), glm::vec3(0.0f), 5.0f};
    glm::vec3 expected = shading::phongTerms({0, 1, 0}, {0, 1, 0}, {0, 0, 0}, m, scene.lights).colour();
    const std::uint8_t* p = img.at(50, 50);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p[c], shading::toUnorm8(expected[c])) << "channel " << c;
    EXPECT_EQ(p[3], 255);
}

TEST(SoftRenderer, SizesThatAreNotTileMultiplesHaveCleanEdges) {
    Scene scene = topDownScene();
    scene.objects = {planeObject(60.0f, 0.0f, {1, 1, 1})};
    scene.lights[0].direction = {0, 1, 0};
    scene.objects[0].material.specular = glm::vec3(0.0f); // flat colour: every pixel the same
    for (auto [w, h] : {std::pair{97, 61}, {1, 1}, {65, 130}, {3, 200}}) {
        Image img = render(scene, w, h, 3);
        const std::uint8_t* ref = img.at(0, 0);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 4; ++c)
                    ASSERT_EQ(img.at(x, y)[c], ref[c]) << w << "x" << h << " at " << x << "," << y;
        EXPECT_EQ(ref[3], 255);
    }
}

TEST(SoftRenderer, EmptySceneIsTheBackground) {
    Scene scene;
    scene.objects.clear();
    scene.background = {0.0f, 0.5f, 1.0f, 0.25f};
    Image img = render(scene, 33, 17);
    for (int y = 0; y < 17; ++y)
        for (int x = 0; x < 33; ++x) {
            const std::uint8_t* p = img.at(x, y);
            ASSERT_TRUE(p[0] == 0 && p[1] == 128 && p[2] == 255 && p[3] == 64);
        }
}

TEST(SoftRenderer, ImpossibleSizesAreErrorsNotCrashes) {
    Scene scene;
    for (auto [w, h] : {std::pair{0, 10}, {10, 0}, {-5, 5}, {100000, 10}, {10, 1 << 20}})
        EXPECT_THROW(render(scene, w, h), Error) << w << "x" << h;
}

TEST(SoftRenderer, DescriptionNamesSimdAndThreads) {
    auto r = makeSoftRenderer();
    Scene scene;
    RenderOptions o;
    o.width = 8, o.height = 8, o.threads = 2;
    r->render(scene, o);
    EXPECT_NE(r->description().find("soft: "), std::string::npos);
    EXPECT_NE(r->description().find("2 threads"), std::string::npos);
    EXPECT_NE(r->description().find(soft::avx512Available() ? "avx512"
                                    : soft::avx2Available() ? "avx2"
                                                            : "sse2"),
              std::string::npos)
        << r->description();
}

// The AVX2 build fuses a·b + c; the SSE2 build rounds each step. Both must stay well inside
// the 2-LSB tolerance against gl, so between themselves they differ by at most 1 LSB, rarely.
TEST(SoftRenderer, Sse2AndAvx2FragmentShadersAgree) {
    if (!soft::avx2Available()) GTEST_SKIP() << "no AVX2 + FMA on this CPU";
    Scene scene;
    Object teapot;
    teapot.mesh = std::make_shared<Mesh>(makeTeapot(8));
    scene.objects = {teapot};
    for (Shading shading : {Shading::Fragment, Shading::Vertex, Shading::Flat}) {
        Image avx2 = render(scene, 320, 240, 2, shading);
        soft::forceSse2ForTesting(true);
        Image sse2 = render(scene, 320, 240, 2, shading);
        soft::forceSse2ForTesting(false);
        int off = 0, far = 0;
        for (std::size_t i = 0; i < avx2.pixels.size(); ++i) {
            int d = std::abs(int(avx2.pixels[i]) - int(sse2.pixels[i]));
            off += d > 0, far += d > 1;
        }
        EXPECT_EQ(far, 0) << int(shading);
        EXPECT_LT(off, int(avx2.pixels.size() / 1000)) << int(shading);
    }
}

// Why an AVX-512-against-AVX2 comparison cannot run here, or null.
const char* noWidthComparison() {
    if (!soft::avx512Available()) return "no AVX-512 on this CPU: the AVX2 paths run alone";
#if defined(__clang__)
    // The two widths round alike because GCC contracts their multiply-adds into the same FMAs
    // (fragment_shader.hpp); clang (the sanitizer preset) contracts the Blinn path differently,
    // 1 LSB apart. The release build — GCC, what `make` builds — is the one this guards.
    return "byte identity across SIMD widths is a property of the GCC build";
#endif
    return nullptr;
}

// The frame with the AVX-512 paths and with AVX2 only: the same bytes.
void expectAvx512EqualsAvx2(const Scene& scene, const RenderOptions& options, const std::string& what) {
    Image avx512 = makeSoftRenderer()->render(scene, options);
    soft::forceAvx2ForTesting(true);
    Image avx2 = makeSoftRenderer()->render(scene, options);
    soft::forceAvx2ForTesting(false);
    EXPECT_EQ(avx512.pixels, avx2.pixels) << what;
}

// The AVX-512 shader (4 quads, 8×2 spans) and sampler must give exactly the AVX2 build's
// bytes: every shading mode, both specular models, two-sided back faces, a minified and a
// magnified map, partial quads along the teapot's edges and whole spans across the plane.
TEST(SoftRenderer, Avx512AndAvx2ImagesAreByteIdentical) {
    if (const char* why = noWidthComparison()) GTEST_SKIP() << why;
    Scene scene = topDownScene();
    scene.camera.eye = {4.0f, 14.0f, 9.0f};
    Object teapot;
    teapot.mesh = std::make_shared<Mesh>(makeTeapot(6));
    teapot.material.diffuseMap = brickTexture(); // 512², minified on the teapot
    teapot.material.specular = glm::vec3(0.6f);
    teapot.material.shininess = 20.0f;
    Object plane = planeObject(12.0f, -1.0f, {0.8f, 0.9f, 1.0f});
    plane.material.diffuseMap = teapot.material.diffuseMap; // magnified near the eye
    scene.objects = {plane, teapot};
    scene.lights = {Light{}};
    scene.lights[0].type = LightType::Point;
    scene.lights[0].position = {2.0f, 6.0f, 3.0f};
    for (Shading shading : {Shading::Fragment, Shading::Vertex, Shading::None, Shading::Flat})
        for (bool blinn : {false, true}) {
            RenderOptions options;
            options.width = 256, options.height = 192, options.threads = 2, options.shading = shading;
            options.specular = blinn ? SpecularModel::Blinn : SpecularModel::Phong;
            options.twoSided = blinn;
            expectAvx512EqualsAvx2(scene, options,
                                   "shading " + std::to_string(int(shading)) + " blinn " + std::to_string(blinn));
        }
}

// The AVX-512 fragment stage packs the covered pixels of quads 16 to a vector (PackedFragments,
// fragment_stage.hpp); AVX2 shades whole quads. Both must give the same bytes wherever packing
// can go wrong: each map with its own LOD (specular and emissive maps of other sizes), a
// bilinear map and a Nearest one (not packed) beside trilinear ones, vertex colours, two-sided
// lighting, shadows and a spot light (worldPos), Shading::None with a colour factor, objects
// alternating within a tile (pixels of one object waiting while another's are packed), and
// an odd image size (quads past the last column and row).
TEST(SoftRenderer, PackedFragmentsShadeAsWholeQuadsDo) {
    if (const char* why = noWidthComparison()) GTEST_SKIP() << why;
    Scene scene = topDownScene();
    scene.camera.eye = {5.0f, 12.0f, 10.0f};
    auto filtered = [](Filter filter, int size) {
        auto texture = std::make_shared<Texture>(*brickTexture());
        texture->filter = filter;
        if (size != texture->width())
            *texture = Texture::fromImage(texture->levels[std::size_t(std::log2(512 / size))]);
        texture->filter = filter;
        return std::shared_ptr<const Texture>(texture);
    };
    Object teapot;
    teapot.mesh = std::make_shared<Mesh>(makeTeapot(6));
    teapot.material.diffuseMap = brickTexture();
    teapot.material.specularMap = filtered(Filter::Trilinear, 64);
    teapot.material.emissiveMap = filtered(Filter::Trilinear, 128);
    teapot.material.emissive = glm::vec3(0.2f, 0.1f, 0.0f);
    teapot.material.specular = glm::vec3(0.6f);
    teapot.material.shininess = 20.0f;
    Object coloured; // a second, smaller teapot with vertex colours and a bilinear map
    auto mesh = std::make_shared<Mesh>(makeTeapot(4));
    for (std::size_t i = 0; i < mesh->positions.size(); ++i)
        mesh->colours.push_back(glm::vec3(0.5f + 0.5f * std::sin(float(i)), 0.7f, 0.5f + 0.5f * std::cos(float(i))));
    coloured.mesh = mesh;
    coloured.material.diffuseMap = filtered(Filter::Bilinear, 128);
    coloured.world = glm::translate(glm::scale(glm::mat4(1.0f), glm::vec3(0.5f)), glm::vec3(4.0f, 1.0f, 3.0f));
    Object nearest = planeObject(12.0f, -1.0f, {0.8f, 0.9f, 1.0f}); // not packed: Nearest
    nearest.material.diffuseMap = filtered(Filter::Nearest, 64);
    Object grid = planeObject(3.0f, -0.5f, {1.0f, 0.6f, 0.4f}); // small triangles, alternating with the teapot's
    grid.mesh = std::make_shared<Mesh>(makeSphere(2.5f, 40, 80));
    grid.world = glm::translate(glm::mat4(1.0f), glm::vec3(-3.0f, 1.0f, 2.0f));
    grid.material.diffuseMap = brickTexture();
    scene.objects = {nearest, teapot, coloured, grid};
    Light spot;
    spot.type = LightType::Spot;
    spot.position = {1.0f, 9.0f, 2.0f};
    spot.spotDirection = {-0.1f, -1.0f, -0.2f};
    spot.cosInner = 0.8f, spot.cosOuter = 0.6f;
    spot.castsShadow = true;
    scene.lights = {Light{}, spot};
    for (Shading shading : {Shading::Fragment, Shading::None, Shading::Flat})
        for (bool twoSided : {false, true}) {
            RenderOptions options;
            options.width = 257, options.height = 191, options.threads = 2, options.shading = shading;
            options.twoSided = twoSided;
            expectAvx512EqualsAvx2(
                scene, options, "shading " + std::to_string(int(shading)) + " two-sided " + std::to_string(twoSided));
        }
    scene.objects[1].material.diffuse = {0.5f, 0.8f, 1.0f}; // None: md = texel × factor, not the texel
    RenderOptions none;
    none.width = 256, none.height = 192, none.shading = Shading::None;
    expectAvx512EqualsAvx2(scene, none, "None with a colour factor");
}

} // namespace

// Soft draws in a floating-point mode of its own (soft_renderer.cpp: FrameFloatMode, denormals
// flushed as llvmpipe flushes them): the caller's rounding mode changes no pixel, and the
// caller's mode comes back after a frame and after a refused one.
TEST(SoftRenderer, CallersFloatingPointModeChangesNothingAndComesBack) {
    Scene scene = topDownScene();
    scene.objects = {planeObject(20.0f, 0.0f, {0.9f, 0.6f, 0.3f})};
    const Image expected = render(scene, 33, 33);
    const unsigned before = _mm_getcsr();
    for (unsigned rounding : {0x2000u, 0x4000u, 0x6000u}) {   // down, up, toward zero
        const unsigned mode = (before & ~0xE040u) | rounding; // and denormals kept
        _mm_setcsr(mode);
        const Image image = render(scene, 33, 33);
        const unsigned after = _mm_getcsr();
        RenderOptions bad;
        bad.width = 0;
        bool refused = false;
        try {
            makeSoftRenderer()->render(scene, bad);
        } catch (const Error&) {
            refused = true;
        }
        const unsigned afterError = _mm_getcsr();
        _mm_setcsr(before);
        EXPECT_EQ(image.pixels, expected.pixels) << "rounding bits " << rounding;
        EXPECT_EQ(after, mode);
        EXPECT_TRUE(refused);
        EXPECT_EQ(afterError, mode);
    }
}

} // namespace phong
