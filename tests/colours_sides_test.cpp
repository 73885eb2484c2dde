// Vertex colours and glTF doubleSided on both back ends (issue 13): a golden image of a small
// hand-written asset for each (an OBJ of `v x y z r g b`, a glTF with unsigned-byte COLOR_0, a
// glTF of a doubleSided and a single-sided quad seen from behind, with and without culling),
// soft within 1 LSB of gl in every shading mode, and the rules that keep today's images: white
// vertex colours change no pixel, and doubleSided on every material is --two-sided.
// Regenerate the goldens with `make golden` after looking at the images.
#include "scene/assets.hpp"
#include "scene/gltf_test_files.hpp"
#include "support/image_expect.hpp"
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace phong::testing {
namespace {

constexpr Shading kEveryShading[] = {Shading::Fragment, Shading::Vertex, Shading::None, Shading::Flat};

// The loaded file as the CLI draws it: framed, lit by the framed sun.
Scene framed(const std::string& meshFile) {
    Scene scene;
    scene.objects = loadMesh(meshFile);
    scene.camera = frameObjects(scene.objects, {}, 1.0f);
    scene.lights = {framedSun(scene.camera)};
    return scene;
}

RenderOptions small(Shading shading = Shading::Fragment, Cull cull = Cull::None) {
    RenderOptions o;
    o.width = o.height = 128;
    o.shading = shading;
    o.cull = cull;
    return o;
}

// The golden image (both back ends against it), then soft against gl within 1 LSB in every
// shading mode.
void checkBothBackEnds(const std::string& name, const Scene& scene, Cull cull = Cull::None) {
    const bool updating = std::getenv("PHONG_UPDATE_GOLDEN") && std::string(std::getenv("PHONG_UPDATE_GOLDEN")) == "1";
    EXPECT_TRUE(matchesGolden(glRenderer().render(scene, small(Shading::Fragment, cull)), name, Tolerance{}));
    if (updating) return;
    EXPECT_TRUE(matchesGolden(softRenderer().render(scene, small(Shading::Fragment, cull)), name, Tolerance{}));
    const Tolerance oneLsb{40.0, 1, 1.0};
    for (Shading shading : kEveryShading) {
        const RenderOptions o = small(shading, cull);
        EXPECT_TRUE(imagesMatch(softRenderer().render(scene, o), glRenderer().render(scene, o), oneLsb,
                                name + "-soft-vs-gl-" + std::to_string(int(shading))));
    }
}

// Two triangles of a quad with a red, green, blue and white corner, and a yellow-cyan-magenta
// triangle beside it, facing +z.
TEST(VertexColoursGolden, ObjSixNumberVertices) {
    auto dir = freshTempDir("golden-obj-colours");
    writeText(dir / "c.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 1 1 0 0 0 1\nv 0 1 0 1 1 1\n"
                             "v 1.2 0 0 1 1 0\nv 2.2 0 0 0 1 1\nv 1.7 1 0 1 0 1\nvn 0 0 1\n"
                             "f 1//1 2//1 3//1 4//1\nf 5//1 6//1 7//1\n");
    checkBothBackEnds("obj-vertex-colours", framed((dir / "c.obj").string()));
}

// glTF's unit triangle with COLOR_0 as normalized unsigned bytes, VEC4 (alpha ignored).
TEST(VertexColoursGolden, GltfColour0UnsignedByteNormalized) {
    GltfBuilder b = triangleGltf();
    std::vector<std::uint8_t> rgba{255, 64, 0, 255, 0, 200, 64, 128, 32, 0, 255, 0};
    b.json["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = b.data(rgba, 5121, "VEC4", true);
    auto path = b.write(freshTempDir("golden-gltf-colours"), "c.gltf", Container::DataUri);
    checkBothBackEnds("gltf-colour0-ubyte", framed(path));
}

// Two unit quads in z = 0 facing −z, seen from the +z side (the framing eye is at +x +y +z):
// the left one's material is doubleSided (lit with the flipped normal, and kept by --cull
// back), the right one's is not (lit from behind: ambient and specular only, and culled).
std::string doubleSidedQuads() {
    GltfBuilder b;
    std::vector<float> positions{0, 0, 0, 0, 1, 0, 1, 1, 0, 1, 0, 0}; // clockwise seen from +z
    std::vector<float> normals{0, 0, -1, 0, 0, -1, 0, 0, -1, 0, 0, -1};
    std::vector<std::uint16_t> indices{0, 1, 2, 0, 2, 3};
    std::size_t p = b.data(positions, 5126, "VEC3"), n = b.data(normals, 5126, "VEC3");
    std::size_t i = b.data(indices, 5123, "SCALAR");
    b.json["materials"] = {{{"doubleSided", true}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.6, 0.2, 1}}}}},
                           {{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.6, 0.9, 1}}}}}};
    for (int m = 0; m < 2; ++m)
        b.mesh({{"attributes", {{"POSITION", p}, {"NORMAL", n}}}, {"indices", i}, {"material", m}});
    b.node({{"mesh", 0}});
    b.node({{"mesh", 1}, {"translation", {1.2, 0, 0}}});
    return b.write(freshTempDir("golden-double-sided"), "q.gltf", Container::DataUri);
}

TEST(DoubleSidedGolden, OneDoubleSidedAndOneSingleSidedQuadSeenFromBehind) {
    checkBothBackEnds("gltf-double-sided-behind", framed(doubleSidedQuads()));
}

TEST(DoubleSidedGolden, BackFaceCullingSparesTheDoubleSidedMaterial) {
    checkBothBackEnds("gltf-double-sided-behind-cull-back", framed(doubleSidedQuads()), Cull::Back);
}

// A mesh without colours is drawn as before, bit for bit; so is one whose colours are all
// white (× 1 is exact), on each back end, in every shading mode.
TEST(VertexColours, WhiteColoursChangeNoPixel) {
    Scene plain = chapterScene();
    Scene white = plain;
    auto mesh = std::make_shared<Mesh>(*plain.objects[0].mesh);
    mesh->colours.assign(mesh->positions.size(), glm::vec3(1.0f));
    white.objects[0].mesh = mesh;
    RenderOptions o;
    o.width = 160, o.height = 120;
    for (Shading shading : kEveryShading) {
        o.shading = shading;
        for (Renderer* r : {&glRenderer(), &softRenderer()})
            EXPECT_EQ(r->render(white, o).pixels, r->render(plain, o).pixels)
                << r->description() << ", shading " << int(shading);
    }
}

// doubleSided on the only material is what --two-sided does for every object, bit for bit.
TEST(DoubleSided, OnEveryMaterialItIsTwoSidedLighting) {
    Scene scene = chapterScene();
    RenderOptions twoSided;
    twoSided.width = 160, twoSided.height = 120;
    twoSided.twoSided = true;
    Scene doubleSided = scene;
    doubleSided.objects[0].material.doubleSided = true;
    RenderOptions plain = twoSided;
    plain.twoSided = false;
    for (Shading shading : kEveryShading) {
        plain.shading = twoSided.shading = shading;
        for (Renderer* r : {&glRenderer(), &softRenderer()})
            EXPECT_EQ(r->render(doubleSided, plain).pixels, r->render(scene, twoSided).pixels)
                << r->description() << ", shading " << int(shading);
    }
}

// A mesh with some colours but not one per position is the caller's bug: each back end names it.
TEST(VertexColours, ColoursOfTheWrongCountAreABackEndError) {
    Scene scene = builtinScene("cube");
    auto mesh = std::make_shared<Mesh>(*scene.objects[0].mesh);
    mesh->colours.assign(3, glm::vec3(1.0f));
    scene.objects[0].mesh = mesh;
    RenderOptions o;
    o.width = o.height = 32;
    for (Renderer* r : {&glRenderer(), &softRenderer()}) {
        const std::string who = r == &glRenderer() ? "gl" : "soft";
        try {
            r->render(scene, o);
            ADD_FAILURE() << who << " rendered it";
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()), who + ": mesh '" + mesh->name + "': 3 colours for " +
                                                 std::to_string(mesh->positions.size()) + " positions");
            EXPECT_EQ(e.code(), ExitCode::Backend);
        }
    }
}

} // namespace
} // namespace phong::testing
