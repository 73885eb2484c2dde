// Golden images: the chapter's scenes at 256×256 against tests/golden/*.png, on both back
// ends (the same file: they must agree). Regenerate with `make golden` after looking at the
// new images; a failure writes test-output/golden-<name>.{actual,expected,diff}.png.
#include "support/image_expect.hpp"
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace phong::testing {
namespace {

RenderOptions square(Shading shading) {
    RenderOptions o;
    o.width = 256;
    o.height = 256;
    o.shading = shading;
    return o;
}

bool updating() {
    const char* u = std::getenv("PHONG_UPDATE_GOLDEN");
    return u && std::string(u) == "1";
}

// The golden images are made by gl (the reference); soft is held to the same file.
void checkGolden(const std::string& name, const Scene& scene, Shading shading) {
    Image gl = glRenderer().render(scene, square(shading));
    EXPECT_TRUE(matchesGolden(gl, name, Tolerance{}));
    if (updating()) return;
    Image soft = softRenderer().render(scene, square(shading));
    EXPECT_TRUE(matchesGolden(soft, name, Tolerance{}));
}

TEST(Golden, ChaptersTeapotPerFragment) { checkGolden("teapot-fragment", chapterScene(), Shading::Fragment); }
TEST(Golden, ChaptersTeapotPerVertex) { checkGolden("teapot-vertex", chapterScene(), Shading::Vertex); }
TEST(Golden, ChaptersTeapotTexturingOnly) { checkGolden("teapot-none", chapterScene(), Shading::None); }
TEST(Golden, SphereFlat) { checkGolden("sphere-flat", builtinScene("sphere"), Shading::Flat); }

} // namespace
} // namespace phong::testing
