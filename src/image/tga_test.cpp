// Tests of readTga: TGA files built byte by byte here (support/texture_files.hpp) decode to
// exactly the texels they hold, in every type, depth and row order read; each kind of damage
// is refused with its one-line message.

#include "image/png.hpp"
#include "image/texture_formats.hpp"
#include "support/error_expect.hpp"
#include "support/image_expect.hpp"
#include "support/texture_files.hpp"

#include <phong/error.hpp>

#include <gtest/gtest.h>

#include <filesystem>

namespace phong {
namespace {

namespace fs = std::filesystem;
using testing::Bytes;
using testing::errorMessage;
using testing::tgaBytes;
using testing::TgaSpec;

// A 3×2 image (odd width: no row is a multiple of 4 bytes), top row first, RGBA.
const std::vector<Bytes> kTop{{10, 20, 30, 200}, {40, 50, 60, 210}, {70, 80, 90, 220}};
const std::vector<Bytes> kBottom{{100, 110, 120, 230}, {130, 140, 150, 240}, {160, 170, 180, 250}};

// The texels of `rows` as the file stores them: BGR(A), `bytes` per pixel.
Bytes stored(const std::vector<std::vector<Bytes>>& rows, int bytes) {
    Bytes out;
    for (const auto& row : rows)
        for (const Bytes& p : row) {
            out.insert(out.end(), {p[2], p[1], p[0]});
            if (bytes == 4) out.push_back(p[3]);
        }
    return out;
}

std::string write(const std::string& name, const Bytes& bytes) {
    fs::path path = testing::freshTempDir("tga-" + name) / (name + ".tga");
    testing::writeBytes(path, bytes);
    return path.string();
}

void expectTexels(const Image& image, const std::vector<std::vector<Bytes>>& rowsTopFirst, bool alpha) {
    ASSERT_EQ(image.width, int(rowsTopFirst[0].size()));
    ASSERT_EQ(image.height, int(rowsTopFirst.size()));
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            Bytes want = rowsTopFirst[std::size_t(y)][std::size_t(x)];
            if (!alpha) want[3] = 255;
            EXPECT_EQ(Bytes(image.at(x, y), image.at(x, y) + 4), want) << "texel " << x << "," << y;
        }
}

TgaSpec trueColour(int depth, std::uint8_t descriptor, const Bytes& data) {
    TgaSpec s;
    s.depth = std::uint8_t(depth), s.descriptor = descriptor, s.width = 3, s.height = 2, s.data = data;
    return s;
}

TEST(ReadTga, TrueColourBottomUpAndTopDownGiveTheSameTexels) {
    expectTexels(readTga(write("bgr24", tgaBytes(trueColour(24, 0x00, stored({kBottom, kTop}, 3))))), {kTop, kBottom},
                 false);
    expectTexels(readTga(write("bgr24-top", tgaBytes(trueColour(24, 0x20, stored({kTop, kBottom}, 3))))),
                 {kTop, kBottom}, false);
    expectTexels(readTga(write("bgra32", tgaBytes(trueColour(32, 0x08, stored({kBottom, kTop}, 4))))), {kTop, kBottom},
                 true);
    // 32 bits with no alpha bits declared: the 4th byte is not alpha.
    expectTexels(readTga(write("bgrx32", tgaBytes(trueColour(32, 0x20, stored({kTop, kBottom}, 4))))), {kTop, kBottom},
                 false);
}

TEST(ReadTga, RightToLeftRowsAreMirrored) {
    std::vector<Bytes> topReversed(kTop.rbegin(), kTop.rend()), bottomReversed(kBottom.rbegin(), kBottom.rend());
    expectTexels(readTga(write("rtl", tgaBytes(trueColour(32, 0x38, stored({topReversed, bottomReversed}, 4))))),
                 {kTop, kBottom}, true);
}

TEST(ReadTga, RlePacketsRunAndCopyAcrossRows) {
    // Pixels in file order (bottom-up): a run of 4 of kBottom[0] crossing into the top row,
    // then a raw packet of the last two.
    Bytes data{0x83, 120, 110, 100, 230, 0x01, 60, 50, 40, 210, 90, 80, 70, 220};
    std::vector<Bytes> bottom(3, kBottom[0]), top{kBottom[0], kTop[1], kTop[2]};
    TgaSpec s = trueColour(32, 0x08, data);
    s.imageType = 10;
    expectTexels(readTga(write("rle32", tgaBytes(s))), {top, bottom}, true);
    // The tests' own encoder, on a picture with runs and without.
    Image noisy(5, 3);
    for (std::size_t i = 0; i < noisy.pixels.size(); ++i) noisy.pixels[i] = std::uint8_t(i < 24 ? 7 : i * 37);
    EXPECT_EQ(readTga(write("rle-noise", testing::tgaOf(noisy, true))).pixels, noisy.pixels);
    EXPECT_EQ(readTga(write("raw-noise", testing::tgaOf(noisy, false))).pixels, noisy.pixels);
}

TEST(ReadTga, GreyRawAndRle) {
    TgaSpec s;
    s.imageType = 3, s.depth = 8, s.descriptor = 0x20, s.width = 2, s.height = 2, s.data = {0, 85, 170, 255};
    std::vector<std::vector<Bytes>> want{{{0, 0, 0, 255}, {85, 85, 85, 255}},
                                         {{170, 170, 170, 255}, {255, 255, 255, 255}}};
    expectTexels(readTga(write("grey", tgaBytes(s))), want, true);
    s.imageType = 11, s.data = {0x00, 0, 0x00, 85, 0x01, 170, 255};
    expectTexels(readTga(write("grey-rle", tgaBytes(s))), want, true);
}

TgaSpec colourMapped(int mapBits, const Bytes& indices) {
    TgaSpec s;
    s.imageType = 1, s.depth = 8, s.descriptor = mapBits == 32 ? 0x28 : 0x20, s.width = 3, s.height = 1;
    s.mapType = 1, s.mapFirst = 2, s.mapLength = 3, s.mapBits = std::uint8_t(mapBits);
    s.map = stored({kTop}, mapBits / 8); // entries 2, 3, 4 are kTop's texels
    s.data = indices;
    return s;
}

TEST(ReadTga, ColourMappedWith24And32BitMapsFromTheFirstEntry) {
    expectTexels(readTga(write("map24", tgaBytes(colourMapped(24, {4, 2, 3})))), {{kTop[2], kTop[0], kTop[1]}}, false);
    expectTexels(readTga(write("map32", tgaBytes(colourMapped(32, {3, 3, 4})))), {{kTop[1], kTop[1], kTop[2]}}, true);
    TgaSpec rle = colourMapped(32, {0x81, 2, 0x00, 4});
    rle.imageType = 9;
    rle.id = {'h', 'i'}; // an image ID to skip
    expectTexels(readTga(write("map-rle", tgaBytes(rle))), {{kTop[0], kTop[0], kTop[2]}}, true);
}

TEST(ReadTga, AColourMapBesideTrueColourPixelsIsSkipped) {
    TgaSpec s = trueColour(24, 0x20, stored({kTop, kBottom}, 3));
    s.mapType = 1, s.mapLength = 2, s.mapBits = 16, s.map = {1, 2, 3, 4};
    expectTexels(readTga(write("unused-map", tgaBytes(s))), {kTop, kBottom}, false);
}

// Each damaged file → `FILE: what`, exit 3.
void expectRefused(const std::string& name, const Bytes& bytes, const std::string& what) {
    std::string path = write(name, bytes);
    EXPECT_EQ(errorMessage([&] { readTga(path); }, ExitCode::BadInput), path + ": " + what) << name;
}

TEST(ReadTga, DamagedHeadersAreRefused) {
    Bytes good = tgaBytes(trueColour(24, 0x20, stored({kTop, kBottom}, 3)));
    expectRefused("short-header", Bytes(good.begin(), good.begin() + 10),
                  "truncated TGA header: the file ends at byte 10");
    TgaSpec s = trueColour(24, 0x20, {});
    s.width = 0;
    expectRefused("no-width", tgaBytes(s), "image has no pixels");
    s.width = 20000;
    expectRefused("huge", tgaBytes(s), "image is 20000x2 pixels, over the limit of 16384 per side and 67108864 in all");
    s = trueColour(16, 0x20, {});
    expectRefused("depth16", tgaBytes(s), "unsupported true-colour TGA depth of 16 bits (phong reads 24 and 32)");
    s = trueColour(24, 0x20, {});
    s.imageType = 32;
    expectRefused("type32", tgaBytes(s),
                  "unknown TGA image type 32 (phong reads 1, 2, 3 and their RLE forms 9, 10, 11)");
    s.imageType = 0;
    expectRefused("type0", tgaBytes(s), "TGA image type 0 holds no image data");
    s = trueColour(24, 0x28, {});
    expectRefused("alpha24", tgaBytes(s), "TGA descriptor's 8 alpha bits do not fit a 24-bit pixel");
    s = trueColour(24, 0x60, {});
    expectRefused("interleaved", tgaBytes(s), "interleaved TGA rows (image descriptor bits 6-7) are not supported");
    s = colourMapped(24, {2, 3, 4});
    s.mapType = 0;
    expectRefused("no-map", tgaBytes(s), "colour-mapped TGA without a colour map");
    s = colourMapped(24, {2, 3, 4});
    s.mapBits = 16;
    expectRefused("map16", tgaBytes(s), "unsupported TGA colour map entry of 16 bits (phong reads 24 and 32)");
}

TEST(ReadTga, DamagedDataIsRefused) {
    Bytes good = tgaBytes(trueColour(24, 0x20, stored({kTop, kBottom}, 3)));
    expectRefused("short-pixels", Bytes(good.begin(), good.end() - 1),
                  "truncated TGA pixel data: the file ends at byte " + std::to_string(good.size() - 1));
    TgaSpec big = trueColour(32, 0x28, {1, 2, 3, 4}); // 16384×4096 texels promised, 4 bytes given
    big.width = 16384, big.height = 4096;
    expectRefused("promises-more", tgaBytes(big), "truncated TGA pixel data: the file ends at byte 22");
    big.imageType = 10;
    expectRefused("promises-more-rle", tgaBytes(big), "truncated TGA RLE data: the file ends at byte 22");
    TgaSpec map = colourMapped(24, {2, 3, 4});
    Bytes bytes = tgaBytes(map);
    expectRefused("short-map", Bytes(bytes.begin(), bytes.begin() + 22),
                  "truncated TGA colour map: the file ends at byte 22");
    expectRefused("index", tgaBytes(colourMapped(24, {2, 5, 4})),
                  "TGA colour index 5 is outside the colour map (entries 2..4)");
    expectRefused("index-low", tgaBytes(colourMapped(24, {1, 2, 4})),
                  "TGA colour index 1 is outside the colour map (entries 2..4)");
    TgaSpec rle = trueColour(24, 0x20, {0x84, 1, 2, 3, 0x01, 4, 5, 6, 7, 8, 9}); // 5 + 2 pixels: one too many
    rle.imageType = 10;
    expectRefused("rle-overrun", tgaBytes(rle),
                  "TGA RLE packet at pixel 5 overruns the 3x2 image (it covers pixels 5..6 of 0..5)");
    rle.data = {0x86, 1, 2, 3};
    expectRefused("rle-overrun-first", tgaBytes(rle),
                  "TGA RLE packet at pixel 0 overruns the 3x2 image (it covers pixels 0..6 of 0..5)");
    rle.data = {0x81, 1, 2, 3, 0x83, 1, 2};
    expectRefused("rle-short", tgaBytes(rle), "truncated TGA RLE data: the file ends at byte 25");
}

TEST(ReadImage, KnowsTgaByItsNameInAnyCaseOrByItsFooter) {
    Bytes tga = tgaBytes(trueColour(24, 0x20, stored({kTop, kBottom}, 3)));
    fs::path dir = testing::freshTempDir("read-image-tga");
    testing::writeBytes(dir / "upper.TGA", tga);
    expectTexels(readImage((dir / "upper.TGA").string()), {kTop, kBottom}, false);
    Bytes withFooter = tga;
    for (int i = 0; i < 8; ++i) withFooter.push_back(0); // no extension area, no developer area
    for (char c : std::string("TRUEVISION-XFILE.")) withFooter.push_back(std::uint8_t(c));
    withFooter.push_back(0);
    testing::writeBytes(dir / "texture.img", withFooter);
    expectTexels(readImage((dir / "texture.img").string()), {kTop, kBottom}, false);
    testing::writeBytes(dir / "texture.dat", tga);
    EXPECT_EQ(errorMessage([&] { readImage((dir / "texture.dat").string()); }, ExitCode::BadInput),
              (dir / "texture.dat").string() +
                  ": not a PNG, JPEG, BMP, WebP or TGA image (a TGA file is known by its .tga name)");
}

} // namespace
} // namespace phong
