// `phong compare`: one panel per variant of the slide plus the heat map, each picture the
// render of its variant, a label drawn in every label strip, the colour scale under the heat
// map only, and a usage error for an unknown slide.
#include "image/compare.hpp"
#include "image/compose.hpp"
#include "image/png.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"

#include <gtest/gtest.h>

namespace phong::testing {
namespace {

constexpr int kWidth = 96, kHeight = 72;
const std::string kScene = "builtin:teapot:6 --backend soft --size 96x72 --eye 20,18,20";

// The picture of panel `i`, cut out of the figure.
Image pictureOf(const Image& figure, const FigureLayout& l, int i) {
    Image out(kWidth, kHeight);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            std::copy_n(figure.at(l.panelLeft(i, kWidth) + x, l.pictureTop() + y), 4, out.at(x, y));
    return out;
}

// Pixels of the strip [top, top + height) over panel i's width that differ from the background.
int inkedPixels(const Image& figure, const FigureLayout& l, int i, int top, int height) {
    int count = 0;
    for (int y = top; y < top + height; ++y)
        for (int x = l.panelLeft(i, kWidth); x < l.panelLeft(i, kWidth) + kWidth; ++x) {
            const std::uint8_t* p = figure.at(x, y);
            count += (p[0] != l.background.r || p[1] != l.background.g || p[2] != l.background.b) ? 1 : 0;
        }
    return count;
}

void expectFigure(const std::string& what, const std::string& extra, const std::vector<std::string>& shadingOf) {
    std::filesystem::path dir = freshTempDir("compare-" + what);
    std::string grid = (dir / "grid.png").string();
    RunResult r = runPhong("compare " + kScene + " " + extra + " --what " + what + " -o " + grid);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    Image figure = readPng(grid);
    const FigureLayout l;
    const int panels = int(shadingOf.size()) + 1; // + the heat map
    ASSERT_EQ(figure.width, l.width(panels, kWidth));
    ASSERT_EQ(figure.height, l.height(kHeight));
    for (int i = 0; i < panels; ++i) {
        EXPECT_GT(inkedPixels(figure, l, i, l.margin, l.labelHeight), 20) << "no label over panel " << i;
        int footer = inkedPixels(figure, l, i, l.pictureTop() + kHeight, l.footerHeight);
        if (i == panels - 1) EXPECT_GT(footer, kWidth) << "no colour scale under the heat map";
        else EXPECT_EQ(footer, 0) << "panel " << i;
    }
    for (std::size_t i = 0; i < shadingOf.size(); ++i) {
        std::string png = (dir / ("panel" + std::to_string(i) + ".png")).string();
        ASSERT_EQ(runPhong("render " + kScene + " " + extra + " " + shadingOf[i] + " -o " + png).exitCode, 0);
        EXPECT_TRUE(imagesMatch(pictureOf(figure, l, int(i)), readPng(png), Tolerance{99.0, 0, 1.0}, "compare-" + what))
            << "panel " << i << " is not the render with " << shadingOf[i];
    }
    int max = 0;
    Image heat = heatMap(pictureOf(figure, l, 0), pictureOf(figure, l, 1), max);
    EXPECT_GT(max, 0);
    EXPECT_TRUE(imagesMatch(pictureOf(figure, l, panels - 1), heat, Tolerance{99.0, 0, 1.0}, "compare-heat-" + what));
}

TEST(Compare, LightingIsTexturingOnlyBesideLit) {
    expectFigure("lighting", "", {"--shading none", "--shading fragment"});
}

TEST(Compare, ShadingIsPerVertexPerFragmentAndFlat) {
    expectFigure("shading", "", {"--shading vertex", "--shading fragment", "--shading flat"});
}

// The chapter's point — per-vertex lighting loses the highlight of a coarse mesh — must be
// plain in `compare --what shading` as it comes: on the teapot at sh = 3 it was 53 dB.
TEST(Compare, ShadingWithoutAMeshShowsACoarseSphereWherePerVertexLosesTheHighlight) {
    std::filesystem::path dir = freshTempDir("compare-shading-default");
    const std::string view = " --backend soft --size 96x72 --eye 20,18,20";
    std::string grid = (dir / "grid.png").string(), vertex = (dir / "v.png").string();
    RunResult r = runPhong("compare --what shading" + view + " -o " + grid);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_EQ(runPhong("render builtin:sphere:8 --shininess 40 --shading vertex" + view + " -o " + vertex).exitCode, 0);
    Image figure = readPng(grid);
    const FigureLayout l;
    EXPECT_TRUE(imagesMatch(pictureOf(figure, l, 0), readPng(vertex), Tolerance{99.0, 0, 1.0}, "compare-default"));
    double psnr = compare(pictureOf(figure, l, 0), pictureOf(figure, l, 1)).psnr;
    EXPECT_LT(psnr, 34.0) << "per-vertex and per-fragment differ plainly";
    EXPECT_GT(psnr, 20.0) << "and still show the same sphere";
}

TEST(Compare, SpecularIsPhongBesideBlinnPhong) {
    expectFigure("specular", "--shininess 20", {"--specular phong", "--specular blinn"});
}

TEST(Compare, UnknownSlideIsAUsageError) {
    RunResult r = runPhong("compare --what gouraud -o /dev/null");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("lighting|shading|specular"), std::string::npos) << r.err;
}

TEST(Compose, HeatColourRunsFromBlackToWhite) {
    EXPECT_EQ(heatColour(0.0f), glm::u8vec3(0, 0, 0));
    EXPECT_EQ(heatColour(1.0f), glm::u8vec3(255, 255, 255));
    int previous = -1; // brighter as the difference grows
    for (float t = 0.0f; t <= 1.0f; t += 0.05f) {
        glm::u8vec3 c = heatColour(t);
        int brightness = c.r + c.g + c.b;
        EXPECT_GE(brightness, previous) << t;
        previous = brightness;
    }
}

} // namespace
} // namespace phong::testing
