// The platform and driver seams: probe() on this machine, several renderers in one process,
// the mesh cache's lifetime rule, and compile logs in backendError.
#include "gl/egl_platform.hpp"
#include "gl/gl_renderer.hpp"
#include "gl/probe.hpp"
#include "gl/program.hpp"
#include "gl/test_scenes.hpp"

#include <gtest/gtest.h>

namespace phong::gl {
namespace {

using namespace phong::gl::testing;

TEST(GlProbe, FindsAnOpenGlEs3ContextAndNamesWhatItTried) {
    Probe p = probe();
    ASSERT_TRUE(p.available) << (p.attempts.empty() ? "" : p.attempts.back());
    ASSERT_FALSE(p.attempts.empty());
    EXPECT_NE(p.attempts.back().find(": ok"), std::string::npos) << p.attempts.back();
    EXPECT_NE(p.renderer.find("OpenGL ES 3"), std::string::npos) << p.renderer;
    // This machine has no GPU: Mesa's llvmpipe is software.
    if (p.renderer.find("llvmpipe") != std::string::npos) {
        EXPECT_FALSE(p.hardware);
    }
}

TEST(GlRenderer, DescriptionNamesTheGlRenderer) {
    GlRenderer renderer;
    EXPECT_EQ(renderer.description().rfind("gl: ", 0), 0u) << renderer.description();
    EXPECT_GT(renderer.description().size(), 4u);
}

Scene colouredQuad(glm::vec3 colour) {
    Scene s = sceneWith(quad(20.0f), {});
    s.objects[0].material.diffuse = colour;
    return s;
}

std::uint8_t centreRed(const Image& image) { return image.at(kSize / 2, kSize / 2)[0]; }

TEST(GlRenderer, SeveralRenderersAliveAtOnceEachDrawTheirOwnFrame) {
    RenderOptions options = smallImage(Shading::None);
    auto a = makeGlRenderer();
    auto b = makeGlRenderer();
    EXPECT_EQ(centreRed(a->render(colouredQuad({1.0f, 0, 0}), options)), 255);
    EXPECT_EQ(centreRed(b->render(colouredQuad({0.6f, 0, 0}), options)), 153);
    EXPECT_EQ(centreRed(a->render(colouredQuad({0.25f, 0, 0}), options)), 64);
    a.reset(); // the shared EGL display must outlive a's context for b
    EXPECT_EQ(centreRed(b->render(colouredQuad({1.0f, 0, 0}), options)), 255);
    b.reset();
    // And sequentially: a fresh renderer after all others have gone re-opens the display.
    auto c = makeGlRenderer();
    EXPECT_EQ(centreRed(c->render(colouredQuad({1.0f, 0, 0}), options)), 255);
}

TEST(GlRenderer, MeshesAreUploadedOncePerMeshAndDroppedWhenTheMeshDies) {
    GlRenderer renderer;
    Scene scene = colouredQuad({1, 1, 1});
    renderer.render(scene, smallImage());
    renderer.render(scene, smallImage());
    EXPECT_EQ(renderer.cachedMeshes(), 1u);
    EXPECT_EQ(renderer.cachedTextures(), 0u); // a null map is not sampled, so nothing is uploaded
    // A new mesh replaces the old one, whose shared_ptr is gone: the old copy is evicted.
    scene.objects[0].mesh = triangle({-5, -5, 0}, {5, -5, 0}, {0, 5, 0}, {0, 0, 1});
    scene.background = {0, 0, 0, 1};
    Image image = renderer.render(scene, smallImage(Shading::None));
    EXPECT_EQ(renderer.cachedMeshes(), 1u);
    EXPECT_EQ(image.at(2, 2)[0], 0) << "the triangle, not the cached quad, was drawn";
    EXPECT_EQ(image.at(32, 32)[0], 255);
}

TEST(GlProgram, ShaderSyntaxErrorIsABackendErrorWithTheCompileLog) {
    EglPlatform platform;
    platform.makeCurrent();
    const std::string vs = "#version 300 es\nvoid main() { gl_Position = vec4(0.0) }\n"; // missing ';'
    const std::string fs = "#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
    try {
        compileProgram(vs, fs, "broken test program");
        FAIL() << "a shader with a syntax error compiled";
    } catch (const Error& e) {
        std::string message = e.what();
        EXPECT_EQ(e.code(), ExitCode::Backend);
        EXPECT_NE(message.find("compiling broken test program (vertex shader) failed: "), std::string::npos) << message;
        EXPECT_NE(message.find("error"), std::string::npos) << "the compiler's log: " << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    }
}

TEST(GlProgram, EveryShadingModeCompilesAndLinks) {
    EglPlatform platform;
    platform.makeCurrent();
    for (Shading s : {Shading::Fragment, Shading::Vertex, Shading::None, Shading::Flat})
        EXPECT_NE(compilePhongProgram(s).program.name(), 0u);
}

} // namespace
} // namespace phong::gl
