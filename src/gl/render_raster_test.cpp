// What the gl back end draws where, independent of lighting: the clear colour, the depth
// test, culling, the texture's rows (texture row 0 = image top row) and the size checks.
#include "gl/gl_renderer.hpp"
#include "gl/test_scenes.hpp"
#include "shading/phong.hpp"

#include <gtest/gtest.h>

namespace phong::gl {
namespace {

using namespace phong::gl::testing;

std::array<int, 4> rgba(const Image& image, int x, int y) {
    const std::uint8_t* p = image.at(x, y);
    return {p[0], p[1], p[2], p[3]};
}

// An unlit object of one colour: Shading::None draws md = white texel × diffuse.
Object solid(std::shared_ptr<const Mesh> mesh, glm::vec3 colour) {
    Object o;
    o.mesh = std::move(mesh);
    o.material.diffuse = colour;
    return o;
}

TEST(GlRaster, BackgroundFillsWhereNothingIsDrawn) {
    Scene scene;
    scene.camera = facingCamera();
    scene.background = {0.2f, 0.4f, 0.6f, 1.0f};
    scene.objects.push_back(solid(triangle({-2, -2, 0}, {2, -2, 0}, {0, 2, 0}, {0, 0, 1}), {1, 1, 1}));
    GlRenderer renderer;
    Image image = renderer.render(scene, smallImage(Shading::None));
    ASSERT_EQ(image.width, kSize);
    ASSERT_EQ(image.height, kSize);
    std::array<int, 4> bg{shading::toUnorm8(0.2f), shading::toUnorm8(0.4f), shading::toUnorm8(0.6f), 255};
    EXPECT_EQ(rgba(image, 0, 0), bg);
    EXPECT_EQ(rgba(image, 63, 63), bg);
    EXPECT_EQ(rgba(image, 32, 32), (std::array<int, 4>{255, 255, 255, 255}));
}

TEST(GlRaster, NearerTriangleWinsWhicheverIsDrawnFirst) {
    auto nearTri = triangle({-5, -5, 2}, {5, -5, 2}, {0, 5, 2}, {0, 0, 1});
    auto farTri = triangle({-5, -5, -2}, {5, -5, -2}, {0, 5, -2}, {0, 0, 1});
    for (bool nearFirst : {true, false}) {
        Scene scene;
        scene.camera = facingCamera();
        Object n = solid(nearTri, {1, 0, 0}), f = solid(farTri, {0, 1, 0});
        scene.objects = nearFirst ? std::vector<Object>{n, f} : std::vector<Object>{f, n};
        GlRenderer renderer;
        Image image = renderer.render(scene, smallImage(Shading::None));
        EXPECT_EQ(rgba(image, 32, 32), (std::array<int, 4>{255, 0, 0, 255})) << "near drawn first: " << nearFirst;
    }
}

TEST(GlRaster, CullBackRemovesABackFacingTriangleAndKeepsAFrontFacingOne) {
    auto front = triangle({-5, -5, 0}, {5, -5, 0}, {0, 5, 0}, {0, 0, 1}); // counter-clockwise on screen
    auto back = triangle({-5, -5, 0}, {0, 5, 0}, {5, -5, 0}, {0, 0, 1});  // clockwise
    Scene scene;
    scene.camera = facingCamera();
    scene.background = {0, 0, 0, 1};
    GlRenderer renderer;
    RenderOptions options = smallImage(Shading::None);
    const std::array<int, 4> white{255, 255, 255, 255}, black{0, 0, 0, 255};
    scene.objects = {solid(back, {1, 1, 1})};
    EXPECT_EQ(rgba(renderer.render(scene, options), 32, 32), white) << "no culling by default";
    options.cull = Cull::Back;
    EXPECT_EQ(rgba(renderer.render(scene, options), 32, 32), black) << "back face culled";
    scene.objects = {solid(front, {1, 1, 1})};
    EXPECT_EQ(rgba(renderer.render(scene, options), 32, 32), white) << "front face kept";
    options.cull = Cull::Front;
    EXPECT_EQ(rgba(renderer.render(scene, options), 32, 32), black) << "front face culled by --cull front";
}

TEST(GlRaster, TextureRowZeroAppearsAtTheTopOfTheImage) {
    // 2x2 texels, row 0 first: red green / blue white. The quad's t = 0 edge is at the top.
    std::vector<std::uint8_t> texels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    Scene scene = sceneWith(quad(kEyeDistance * 1.25f), {});
    scene.objects[0].material.diffuseMap = texture(2, 2, texels, Filter::Nearest);
    GlRenderer renderer;
    Image image = renderer.render(scene, smallImage(Shading::None));
    EXPECT_EQ(rgba(image, 16, 16), (std::array<int, 4>{255, 0, 0, 255})) << "top left";
    EXPECT_EQ(rgba(image, 48, 16), (std::array<int, 4>{0, 255, 0, 255})) << "top right";
    EXPECT_EQ(rgba(image, 16, 48), (std::array<int, 4>{0, 0, 255, 255})) << "bottom left";
    EXPECT_EQ(rgba(image, 48, 48), (std::array<int, 4>{255, 255, 255, 255})) << "bottom right";
}

TEST(GlRaster, TrilinearMagnificationReproducesTexelsNearTheirCentres) {
    // A 2x2 map with its (complete) mip chain, magnified: GL samples level 0 with LINEAR.
    std::vector<std::uint8_t> texels = {200, 0, 0, 255, 0, 100, 0, 255, 0, 0, 50, 255, 10, 20, 30, 255};
    // The quad spans exactly the view, so pixels 15 and 48 sit 1/64 texel outside the texel
    // centres, toward the clamped edge: both bilinear taps are the same texel.
    Scene scene = sceneWith(quad(kEyeDistance), {});
    scene.objects[0].material.diffuseMap = texture(2, 2, texels, Filter::Trilinear);
    GlRenderer renderer;
    Image image = renderer.render(scene, smallImage(Shading::None));
    auto near = [](std::array<int, 4> a, std::array<int, 4> b) {
        for (int c = 0; c < 4; ++c)
            if (std::abs(a[c] - b[c]) > 4) return false;
        return true;
    };
    EXPECT_TRUE(near(rgba(image, 15, 15), {200, 0, 0, 255}));
    EXPECT_TRUE(near(rgba(image, 48, 15), {0, 100, 0, 255}));
    EXPECT_TRUE(near(rgba(image, 15, 48), {0, 0, 50, 255}));
    EXPECT_TRUE(near(rgba(image, 48, 48), {10, 20, 30, 255}));
}

TEST(GlRaster, SizeOutsideTheRenderbufferLimitIsABackendError) {
    Scene scene = sceneWith(quad(1.0f), {});
    GlRenderer renderer;
    RenderOptions options = smallImage();
    options.width = 0;
    try {
        renderer.render(scene, options);
        FAIL() << "a 0-wide image rendered";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::Backend);
        EXPECT_NE(std::string(e.what()).find("GL_MAX_RENDERBUFFER_SIZE"), std::string::npos) << e.what();
    }
    options.width = 1 << 20;
    EXPECT_THROW(renderer.render(scene, options), Error);
    // The renderer is still usable after a refused frame.
    EXPECT_EQ(renderer.render(scene, smallImage()).width, kSize);
}

TEST(GlRaster, MoreLightsThanTheBlockHoldsIsABackendError) {
    Scene scene = sceneWith(quad(1.0f), std::vector<Light>(9));
    GlRenderer renderer;
    try {
        renderer.render(scene, smallImage());
        FAIL() << "nine lights rendered";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::Backend);
    }
}

} // namespace
} // namespace phong::gl
