// Tests of the MTL maps beyond map_Kd: map_Ks and map_Ke, the -s/-o/-clamp options (baked
// into the object's uvs in OBJ's convention), warnings for the other options, d/Tr → opacity,
// and a JPEG colour map read through readImage.

#include "image/png.hpp"
#include "scene/assets.hpp"
#include "scene/obj_test_files.hpp"

#include <gtest/gtest.h>
#include <jpeglib.h>

#include <cstdio>

namespace phong {
namespace {

using testing::writeFiles;

// One triangle whose corners have OBJ uvs (0,0), (1,0), (0,1), using material m of a.mtl.
const char* kObj = "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n";

std::filesystem::path withTexture(const std::string& folder, const std::string& mtl) {
    std::filesystem::path dir = writeFiles(folder, {{"a.obj", kObj}, {"a.mtl", mtl}});
    Image grey(2, 2);
    std::fill(grey.pixels.begin(), grey.pixels.end(), std::uint8_t(128));
    writePng(grey, (dir / "t.png").string());
    return dir;
}

TEST(LoadMtlMaps, SpecularAndEmissiveMapsAreRead) {
    std::filesystem::path dir = withTexture("mtl-maps", "newmtl m\nmap_Ks t.png\nmap_Ke t.png\n");
    Material m = loadObj((dir / "a.obj").string()).at(0).material;
    ASSERT_NE(m.specularMap, nullptr);
    ASSERT_NE(m.emissiveMap, nullptr);
    EXPECT_EQ(m.specularMap, m.emissiveMap); // one file, one texture
    EXPECT_EQ(m.diffuseMap, nullptr);
    EXPECT_EQ(m.specularMap->levels[0].pixels[0], 128);
}

TEST(LoadMtlMaps, ScaleAndOffsetAreBakedIntoTheUvsBeforeTheFlip) {
    std::filesystem::path dir = withTexture("mtl-scale", "newmtl m\nmap_Kd -s 2 3 1 -o 0.5 0.25 t.png\n");
    std::vector<Object> objects = loadObj((dir / "a.obj").string());
    // OBJ (u, v) → (2u + 0.5, 3v + 0.25) → stored (u', 1 − v').
    EXPECT_EQ(objects.at(0).mesh->uvs, (std::vector<glm::vec2>{{0.5f, 0.75f}, {2.5f, 0.75f}, {0.5f, -2.25f}}));
    EXPECT_EQ(objects[0].material.diffuseMap->wrap, Wrap::Repeat);
}

TEST(LoadMtlMaps, ClampOnGivesAClampedCopyOfTheTexture) {
    std::filesystem::path dir =
        withTexture("mtl-clamp", "newmtl m\nmap_Kd -clamp on t.png\nmap_Ks -clamp off t.png\n");
    Material m = loadObj((dir / "a.obj").string()).at(0).material;
    EXPECT_EQ(m.diffuseMap->wrap, Wrap::ClampToEdge);
    EXPECT_EQ(m.specularMap->wrap, Wrap::Repeat);
    EXPECT_NE(m.diffuseMap, m.specularMap);
    EXPECT_EQ(m.diffuseMap->levels[0].pixels, m.specularMap->levels[0].pixels);
}

TEST(LoadMtlMaps, OtherOptionsAreAWarningNamingFileLineAndOption) {
    std::filesystem::path dir = withTexture("mtl-warn", "newmtl m\nmap_Kd -bm 0.5 -mm 0 1 -blendu off t.png\n");
    std::string mtl = (dir / "a.mtl").string();
    ::testing::internal::CaptureStderr();
    Material m = loadObj((dir / "a.obj").string()).at(0).material;
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), mtl + ":2: warning: 'map_Kd' option '-bm' ignored\n" + mtl +
                                                            ":2: warning: 'map_Kd' option '-mm' ignored\n" + mtl +
                                                            ":2: warning: 'map_Kd' option '-blendu' ignored\n");
    EXPECT_NE(m.diffuseMap, nullptr); // the file name after the options is still found
}

TEST(LoadMtlMaps, DissolveAndTransparencyBecomeOpacity) {
    std::filesystem::path dir = writeFiles("mtl-opacity", {{"a.obj", kObj}, {"a.mtl", "newmtl m\nd 0.25\n"}});
    EXPECT_FLOAT_EQ(loadObj((dir / "a.obj").string()).at(0).material.opacity, 0.25f);
    testing::writeText(dir / "a.mtl", "newmtl m\nTr 0.25\n");
    EXPECT_FLOAT_EQ(loadObj((dir / "a.obj").string()).at(0).material.opacity, 0.75f);
}

// An 8×8 JPEG of one colour, written by libjpeg here (quality 100: the colour survives ±2).
void writeJpeg(const std::filesystem::path& path, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    ASSERT_NE(file, nullptr);
    jpeg_compress_struct cinfo{};
    jpeg_error_mgr errors{};
    cinfo.err = jpeg_std_error(&errors);
    jpeg_create_compress(&cinfo);
    jpeg_stdio_dest(&cinfo, file);
    cinfo.image_width = 8;
    cinfo.image_height = 8;
    cinfo.input_components = 3;
    cinfo.in_color_space = JCS_RGB;
    jpeg_set_defaults(&cinfo);
    jpeg_set_quality(&cinfo, 100, TRUE);
    jpeg_start_compress(&cinfo, TRUE);
    std::uint8_t row[8 * 3];
    for (int x = 0; x < 8; ++x) row[3 * x] = r, row[3 * x + 1] = g, row[3 * x + 2] = b;
    while (cinfo.next_scanline < 8) {
        JSAMPROW rows[1] = {row};
        jpeg_write_scanlines(&cinfo, rows, 1);
    }
    jpeg_finish_compress(&cinfo);
    jpeg_destroy_compress(&cinfo);
    std::fclose(file);
}

TEST(LoadMtlMaps, AJpegColourMapLoads) {
    std::filesystem::path dir = writeFiles("mtl-jpeg", {{"a.obj", kObj}, {"a.mtl", "newmtl m\nmap_Kd brick.jpg\n"}});
    writeJpeg(dir / "brick.jpg", 200, 100, 50);
    Material m = loadObj((dir / "a.obj").string()).at(0).material;
    ASSERT_NE(m.diffuseMap, nullptr);
    ASSERT_EQ(m.diffuseMap->width(), 8);
    const std::uint8_t* p = m.diffuseMap->levels[0].at(3, 3);
    EXPECT_NEAR(p[0], 200, 2);
    EXPECT_NEAR(p[1], 100, 2);
    EXPECT_NEAR(p[2], 50, 2);
    EXPECT_EQ(p[3], 255);
}

} // namespace
} // namespace phong
