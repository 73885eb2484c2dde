// Framing and light for a model phong has never seen (issue 13), as a user meets them on the
// command line: whatever camera options are given, the model fills most of the image's
// shorter side without being clipped, and the default sun lets a box's faces read apart.
#include "image/png.hpp"
#include "scene/gltf_test_files.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <sstream>

namespace phong::testing {
namespace {

// An axis-aligned box from `lo` to `hi`, one normal per face (flat faces, counter-clockwise).
std::string boxObj(glm::vec3 lo, glm::vec3 hi) {
    std::ostringstream obj;
    obj.precision(9);
    for (int i = 0; i < 8; ++i)
        obj << "v " << (i & 1 ? hi.x : lo.x) << ' ' << (i & 2 ? hi.y : lo.y) << ' ' << (i & 4 ? hi.z : lo.z) << '\n';
    obj << "vn -1 0 0\nvn 1 0 0\nvn 0 -1 0\nvn 0 1 0\nvn 0 0 -1\nvn 0 0 1\n";
    obj << "f 1//1 5//1 7//1 3//1\nf 2//2 4//2 8//2 6//2\nf 1//3 2//3 6//3 5//3\n"
           "f 3//4 7//4 8//4 4//4\nf 1//5 3//5 4//5 2//5\nf 5//6 6//6 8//6 7//6\n";
    return obj.str();
}

struct Coverage {
    int minX = 1 << 30, minY = 1 << 30, maxX = -1, maxY = -1, pixels = 0;
    int width() const { return maxX - minX + 1; }
    int height() const { return maxY - minY + 1; }
};

// The pixels that are not the black background.
Coverage coverage(const Image& image) {
    Coverage c;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            if (p[0] + p[1] + p[2] == 0) continue;
            c.minX = std::min(c.minX, x), c.maxX = std::max(c.maxX, x);
            c.minY = std::min(c.minY, y), c.maxY = std::max(c.maxY, y);
            ++c.pixels;
        }
    return c;
}

Image render(const std::string& folder, const std::string& obj, const std::string& options) {
    auto dir = freshTempDir(folder);
    writeFile((dir / "m.obj").string(), obj);
    std::string out = (dir / "o.png").string();
    RunResult r = runPhong("render --backend soft --size 160x120 --background 0,0,0 " + (dir / "m.obj").string() + " " +
                           options + " -o " + out);
    EXPECT_EQ(r.exitCode, 0) << options << ": " << r.err;
    return r.exitCode == 0 ? readPng(out) : Image(160, 120);
}

// Most of the shorter side (the height here), and nothing touching the image's edges.
void expectFramed(const Image& image, const std::string& what) {
    Coverage c = coverage(image);
    EXPECT_GE(std::max(c.height(), c.width() * 120 / 160), 120 * 6 / 10) << what; // ≥ 60 % of the short side
    EXPECT_GT(c.minX, 0) << what;
    EXPECT_GT(c.minY, 0) << what;
    EXPECT_LT(c.maxX, 159) << what;
    EXPECT_LT(c.maxY, 119) << what;
}

TEST(Framing, AutoFramedModelFillsMostOfTheShorterSide) {
    expectFramed(render("framing-auto", boxObj({0, 0, 0}, {0.01f, 0.02f, 0.01f}), ""), "auto");
}

TEST(Framing, EachPartialCameraOptionKeepsTheFraming) {
    std::string box = boxObj({-1, -1, -1}, {1, 1, 1});
    expectFramed(render("framing-fovy", box, "--fovy 30"), "--fovy 30");
    expectFramed(render("framing-fovy-wide", box, "--fovy 100"), "--fovy 100");
    expectFramed(render("framing-at", box, "--at 0,0,0"), "--at");
    expectFramed(render("framing-near", boxObj({0, 0, 0}, {0.01f, 0.01f, 0.01f}), "--far 1000"), "--far");
}

// A Z-up tall box seen with --up 0,0,1: from the side (taller than wide), never from inside.
TEST(Framing, UpGivenTurnsTheDefaultEyeDirection) {
    Image image = render("framing-up", boxObj({0, 0, 0}, {1, 1, 4}), "--up 0,0,1");
    expectFramed(image, "--up 0,0,1");
    Coverage c = coverage(image);
    EXPECT_GT(c.height(), c.width());
}

// --eye on a small mesh: near and far come from the mesh as seen from there, not the chapter's
// near plane 5 (which clipped it away).
TEST(Framing, EyeGivenOnASmallMeshIsNotClipped) {
    Image image =
        render("framing-eye", boxObj({-0.01f, -0.01f, -0.01f}, {0.01f, 0.01f, 0.01f}), "--eye 0.03,0.03,0.03");
    Coverage c = coverage(image);
    EXPECT_GT(c.pixels, 160 * 120 / 10);
}

TEST(Framing, HugeCoordinatesFrameWithoutOverflow) {
    Image image = render("framing-huge", "v -1e30 -1e30 0\nv 1e30 -1e30 0\nv 0 1e30 0\nf 1 2 3\n", "");
    EXPECT_GT(coverage(image).pixels, 160 * 120 / 10);
}

// The default sun of an auto-framed mesh lights a box's three visible faces differently.
TEST(Framing, DefaultSunLetsABoxsFacesReadApart) {
    Image image = render("framing-sun", boxObj({-1, -1, -1}, {1, 1, 1}), "--shininess 1000");
    std::map<int, int> greys; // red level → pixels (the light and the box are grey)
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (const std::uint8_t* p = image.at(x, y); p[0] + p[1] + p[2] > 0) ++greys[p[0]];
    std::vector<std::pair<int, int>> byCount; // (pixels, level), the three faces first
    for (auto [level, count] : greys) byCount.push_back({count, level});
    std::sort(byCount.rbegin(), byCount.rend());
    ASSERT_GE(byCount.size(), 3u);
    std::vector<int> faces{byCount[0].second, byCount[1].second, byCount[2].second};
    std::sort(faces.begin(), faces.end());
    // sh 1000: no highlight blends them; the faces' n·l differ by ≥ 0.1 (≈ 23 levels of 0.9 · 255).
    EXPECT_GE(faces[1] - faces[0], 20);
    EXPECT_GE(faces[2] - faces[1], 20);
}

} // namespace
} // namespace phong::testing

namespace phong::testing {
namespace {

// What used to be refused loads on the command line with its warning on stderr (exit 0), and
// --strict makes it the exit-3 error it was.
TEST(LenientCli, WarningsByDefaultAndStrictFails) {
    auto dir = freshTempDir("lenient-cli");
    std::string obj = (dir / "m.obj").string(), out = (dir / "o.png").string();
    writeFile(obj, "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl None\nf 1 2 3\n");
    RunResult lenient = runPhong("render --backend soft --size 32x24 " + obj + " -o " + out);
    EXPECT_EQ(lenient.exitCode, 0) << lenient.err;
    EXPECT_EQ(lenient.err,
              obj +
                  ":1: warning: cannot open material library 'gone.mtl': No such file or directory; its "
                  "materials are drawn with the default material\n" +
                  obj + ":5: warning: unknown material 'None' (in no mtllib); drawn with the default material\n");
    std::filesystem::remove(out);
    RunResult strict = runPhong("render --backend soft --size 32x24 --strict " + obj + " -o " + out);
    EXPECT_EQ(strict.exitCode, 3);
    EXPECT_EQ(strict.err, "phong: " + obj +
                              ":1: cannot open material library 'gone.mtl': No such file or directory; its materials "
                              "are drawn with the default material\n");
    EXPECT_FALSE(std::filesystem::exists(out)); // no output on an error
}

} // namespace
} // namespace phong::testing

namespace phong::testing {
namespace {

// --camera N frames with the glTF file's camera; an index the file lacks is a usage error.
TEST(CameraCli, FileCameraIsUsedAndAMissingOneNamesTheFlag) {
    GltfBuilder b = triangleGltf();
    // Looking down −z at the triangle from z = 5, 60° vertical field of view: the unit
    // triangle covers a small part of the image in its upper right quadrant.
    b.json["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 1.0472}, {"znear", 0.1}}}}};
    b.node({{"camera", 0}, {"translation", {0, 0, 5}}});
    b.scene({0, 1});
    auto dir = freshTempDir("camera-cli");
    std::string gltf = b.write(dir, "c.gltf", Container::DataUri), out = (dir / "o.png").string();
    RunResult r = runPhong("render --backend soft --size 160x120 --background 0,0,0 --camera 0 " + gltf + " -o " + out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    Coverage c = coverage(readPng(out));
    EXPECT_GE(c.minX, 80); // right of the centre column: x ≥ 0 in the camera's view
    EXPECT_LE(c.maxY, 60); // above the centre row
    EXPECT_GT(c.pixels, 50);
    RunResult bad = runPhong("render --backend soft --camera 5 " + gltf + " -o " + out);
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--camera: expected 0..0"), std::string::npos) << bad.err;
}

} // namespace
} // namespace phong::testing
