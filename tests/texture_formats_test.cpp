// TGA, BMP and WebP textures through the CLI: an OBJ whose MTL names a .tga/.bmp/.webp map_Kd
// renders byte for byte as the same texels given as PNG, on both back ends; a damaged texture
// file is exit 3 with one line naming the MTL line, the file and what is wrong, and no image.
#include "image/png.hpp"
#include "image/texture_formats.hpp"
#include "support/image_expect.hpp"
#include "support/run_phong.hpp"
#include "support/texture_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace phong::testing {
namespace {

namespace fs = std::filesystem;

// A square seen from the front, uvs 0..1 over it, material m of FORMAT.mtl.
std::string quadObj(const std::string& mtl) {
    return "mtllib " + mtl +
           "\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
           "usemtl m\nf 1/1/1 2/2/1 3/3/1 4/4/1\n";
}

// 8×8 opaque texels, no two neighbours alike, with a few runs for the TGA encoder's RLE.
Image texels() {
    Image image(8, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            std::uint8_t* p = image.at(x, y);
            const bool run = y == 2 && x < 5;
            p[0] = std::uint8_t(run ? 200 : 30 * x + 5), p[1] = std::uint8_t(run ? 40 : 29 * y + 9);
            p[2] = std::uint8_t(run ? 90 : 17 * (x ^ y)), p[3] = 255;
        }
    return image;
}

// Writes FORMAT.obj + FORMAT.mtl naming `texture`; returns the OBJ's path.
std::string texturedQuad(const fs::path& dir, const std::string& format, const std::string& texture) {
    writeFile((dir / (format + ".mtl")).string(), "newmtl m\nmap_Kd " + texture + "\n");
    writeFile((dir / (format + ".obj")).string(), quadObj(format + ".mtl"));
    return (dir / (format + ".obj")).string();
}

Image render(const std::string& obj, const std::string& backend, const fs::path& out) {
    RunResult r = runPhong("render " + obj + " --backend " + backend + " --size 64x48 -o " + out.string());
    EXPECT_EQ(r.exitCode, 0) << obj << ": " << r.err;
    return r.exitCode == 0 ? readPng(out.string()) : Image{};
}

std::size_t distinctColours(const Image& image) {
    std::set<std::uint32_t> colours;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4)
        colours.insert(std::uint32_t(image.pixels[i]) << 16 | std::uint32_t(image.pixels[i + 1]) << 8 |
                       image.pixels[i + 2]);
    return colours.size();
}

TEST(TextureFormats, TgaBmpAndWebpTexturesRenderByteIdenticallyToThePng) {
    fs::path dir = freshTempDir("texture-formats");
    const Image t = texels();
    writePng(t, (dir / "t.png").string());
    writeBytes(dir / "t.tga", tgaOf(t, true));
    writeBytes(dir / "t.bmp", bmpOf(t));
    std::vector<std::string> formats{"tga", "bmp"};
    if (webpSupported()) {
        writeBytes(dir / "t.webp", webpOf(t));
        formats.push_back("webp");
    }
    const std::string png = texturedQuad(dir, "png", "t.png");
    for (const char* backend : {"soft", "gl"}) {
        const Image expected = render(png, backend, dir / (std::string("png-") + backend + ".png"));
        EXPECT_GT(distinctColours(expected), 8u) << "the texture should show"; // not one flat colour
        for (const std::string& format : formats) {
            const std::string obj = texturedQuad(dir, format, "t." + format);
            const Image got = render(obj, backend, dir / (format + "-" + backend + ".png"));
            EXPECT_EQ(got.pixels, expected.pixels) << format << " on " << backend;
        }
    }
}

TEST(TextureFormats, TextureOptionTakesATgaOrBmpToo) {
    fs::path dir = freshTempDir("texture-formats-option");
    const Image t = texels();
    writePng(t, (dir / "t.png").string());
    writeBytes(dir / "t.TGA", tgaOf(t, false)); // a .tga name in capitals
    writeBytes(dir / "t.bmp", bmpOf(t));
    std::vector<Image> images;
    for (const char* name : {"t.png", "t.TGA", "t.bmp"}) {
        fs::path out = dir / (std::string(name) + ".out.png");
        RunResult r = runPhong("render builtin:cube --backend soft --size 48x48 --texture " + (dir / name).string() +
                               " -o " + out.string());
        ASSERT_EQ(r.exitCode, 0) << r.err;
        images.push_back(readPng(out.string()));
    }
    EXPECT_EQ(images[1].pixels, images[0].pixels);
    EXPECT_EQ(images[2].pixels, images[0].pixels);
}

// A texture file with damage `what`: exit 3, one line, `phong: MTL:2: map_Kd: FILE: what`, no image.
void expectRefused(const fs::path& dir, const std::string& name, const Bytes& bytes, const std::string& what) {
    const fs::path file = dir / name;
    writeBytes(file, bytes);
    const std::string obj = texturedQuad(dir, "bad", name);
    const fs::path out = dir / "never.png";
    RunResult r = runPhong("render " + obj + " --backend soft --size 16x16 -o " + out.string());
    EXPECT_EQ(r.exitCode, 3) << name << ": " << r.err;
    EXPECT_EQ(r.err, "phong: " + (dir / "bad.mtl").string() + ":2: map_Kd: " + file.string() + ": " + what + "\n")
        << name;
    EXPECT_FALSE(fs::exists(out)) << name;
}

TEST(TextureFormats, DamagedTgaIsExitThreeNamingTheDamage) {
    fs::path dir = freshTempDir("texture-formats-bad-tga");
    const Bytes good = tgaOf(texels(), false);
    expectRefused(dir, "header.tga", Bytes(good.begin(), good.begin() + 12),
                  "truncated TGA header: the file ends at byte 12");
    expectRefused(dir, "pixels.tga", Bytes(good.begin(), good.end() - 5),
                  "truncated TGA pixel data: the file ends at byte " + std::to_string(good.size() - 5));
    Bytes zero = good;
    zero[12] = zero[13] = 0; // width 0
    expectRefused(dir, "zero.tga", zero, "image has no pixels");
    Bytes depth = good;
    depth[16] = 16;
    depth[17] = 0x20;
    expectRefused(dir, "depth.tga", depth, "unsupported true-colour TGA depth of 16 bits (phong reads 24 and 32)");
    TgaSpec rle;
    rle.imageType = 10, rle.depth = 24, rle.descriptor = 0, rle.width = 2, rle.height = 2, rle.data = {0x84, 1, 2, 3};
    expectRefused(dir, "overrun.tga", tgaBytes(rle),
                  "TGA RLE packet at pixel 0 overruns the 2x2 image (it covers pixels 0..4 of 0..3)");
    TgaSpec mapped;
    mapped.imageType = 1, mapped.depth = 8, mapped.descriptor = 0, mapped.width = 2, mapped.height = 1;
    mapped.mapType = 1, mapped.mapLength = 2, mapped.mapBits = 24, mapped.map = {1, 2, 3, 4, 5, 6};
    mapped.data = {1, 2};
    expectRefused(dir, "index.tga", tgaBytes(mapped), "TGA colour index 2 is outside the colour map (entries 0..1)");
    TgaSpec type;
    type.imageType = 33;
    expectRefused(dir, "type.tga", tgaBytes(type),
                  "unknown TGA image type 33 (phong reads 1, 2, 3 and their RLE forms 9, 10, 11)");
}

TEST(TextureFormats, DamagedBmpAndWebpAreExitThreeNamingTheDamage) {
    fs::path dir = freshTempDir("texture-formats-bad-bmp");
    const Bytes good = bmpOf(texels());
    expectRefused(dir, "header.bmp", Bytes(good.begin(), good.begin() + 30),
                  "truncated BMP header: the file ends at byte 30");
    expectRefused(dir, "pixels.bmp", Bytes(good.begin(), good.end() - 1),
                  "truncated BMP pixel data: the file ends at byte " + std::to_string(good.size() - 1));
    BmpSpec s;
    s.width = 0;
    expectRefused(dir, "zero.bmp", bmpBytes(s), "image has no pixels");
    s.width = 1, s.bits = 4;
    expectRefused(dir, "depth.bmp", bmpBytes(s), "unsupported BMP depth of 4 bits (phong reads 8, 24 and 32)");
    s.bits = 8, s.coloursUsed = 1, s.palette = {9, 9, 9, 0}, s.rows = {1, 0, 0, 0};
    expectRefused(dir, "index.bmp", bmpBytes(s), "BMP palette index 1 is outside the palette (entries 0..0)");
    if (!webpSupported()) return;
    const Bytes webp = webpOf(texels());
    expectRefused(dir, "cut.webp", Bytes(webp.begin(), webp.begin() + std::ptrdiff_t(webp.size() / 2)),
                  "truncated WebP data");
}

} // namespace
} // namespace phong::testing
