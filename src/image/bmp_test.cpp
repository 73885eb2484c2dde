// Tests of readBmp: BMP files built byte by byte here (support/texture_files.hpp) decode to
// exactly the texels they hold — each header, depth, compression and row order read, row
// padding included; each kind of damage is refused with its one-line message.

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
using testing::bmpBytes;
using testing::BmpSpec;
using testing::Bytes;
using testing::errorMessage;

// A 3×2 image: 3 pixels of 3 bytes make 9, padded to 12 — every row has padding.
const std::vector<Bytes> kTop{{10, 20, 30, 255}, {40, 50, 60, 255}, {70, 80, 90, 255}};
const std::vector<Bytes> kBottom{{100, 110, 120, 255}, {130, 140, 150, 255}, {160, 170, 180, 255}};

// Rows as the file stores them: BGR (+ a 4th byte `x`), each padded to 4 bytes with 0xEE.
Bytes stored(const std::vector<std::vector<Bytes>>& rows, int bytes, std::uint8_t x = 0) {
    Bytes out;
    for (const auto& row : rows) {
        for (const Bytes& p : row) {
            out.insert(out.end(), {p[2], p[1], p[0]});
            if (bytes == 4) out.push_back(x);
        }
        while (out.size() % 4) out.push_back(0xEE);
    }
    return out;
}

std::string write(const std::string& name, const Bytes& bytes) {
    fs::path path = testing::freshTempDir("bmp-" + name) / (name + ".bmp");
    testing::writeBytes(path, bytes);
    return path.string();
}

void expectTexels(const Image& image, const std::vector<std::vector<Bytes>>& rowsTopFirst) {
    ASSERT_EQ(image.width, int(rowsTopFirst[0].size()));
    ASSERT_EQ(image.height, int(rowsTopFirst.size()));
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            EXPECT_EQ(Bytes(image.at(x, y), image.at(x, y) + 4), rowsTopFirst[std::size_t(y)][std::size_t(x)])
                << "texel " << x << "," << y;
}

BmpSpec rgb(int bits, int height, const Bytes& rows) {
    BmpSpec s;
    s.width = 3, s.height = height, s.bits = std::uint16_t(bits), s.rows = rows;
    return s;
}

TEST(ReadBmp, Rgb24BottomUpAndTopDownWithRowPadding) {
    expectTexels(readBmp(write("rgb24", bmpBytes(rgb(24, 2, stored({kBottom, kTop}, 3))))), {kTop, kBottom});
    expectTexels(readBmp(write("rgb24-top", bmpBytes(rgb(24, -2, stored({kTop, kBottom}, 3))))), {kTop, kBottom});
}

TEST(ReadBmp, Rgb32IgnoresTheFourthByteInEveryHeaderVersion) {
    for (std::uint32_t header : {40u, 108u, 124u}) {
        BmpSpec s = rgb(32, 2, stored({kBottom, kTop}, 4, 0x11));
        s.headerSize = header;
        expectTexels(readBmp(write("rgb32-" + std::to_string(header), bmpBytes(s))), {kTop, kBottom});
    }
}

TEST(ReadBmp, BitfieldsAfterAnInfoHeaderAndInsideV4AndV5) {
    BmpSpec s = rgb(32, -2, stored({kTop, kBottom}, 4, 0x80));
    s.compression = 3;
    s.masks = {0x00ff0000, 0x0000ff00, 0x000000ff, 0}; // a 40-byte header carries no alpha mask
    expectTexels(readBmp(write("bitfields40", bmpBytes(s))), {kTop, kBottom});
    s.headerSize = 108;
    s.masks[3] = 0xff000000;
    std::vector<Bytes> top = kTop, bottom = kBottom;
    for (Bytes& p : top) p[3] = 0x80;
    for (Bytes& p : bottom) p[3] = 0x80;
    expectTexels(readBmp(write("bitfields108", bmpBytes(s))), {top, bottom});
    Image noisy(5, 3); // the tests' own V5 writer
    for (std::size_t i = 0; i < noisy.pixels.size(); ++i) noisy.pixels[i] = std::uint8_t(i * 53 + 1);
    EXPECT_EQ(readBmp(write("v5", testing::bmpOf(noisy))).pixels, noisy.pixels);
}

TEST(ReadBmp, WideMasksAreScaledToEightBitsRounded) {
    BmpSpec s;
    s.width = 1, s.height = 1, s.bits = 32, s.compression = 3, s.headerSize = 124;
    s.masks = {0x3ff00000, 0x000ffc00, 0x000003ff, 0xc0000000}; // 10-10-10-2
    s.rows = {0xff, 0x03, 0x08, 0x40};                          // R 0, G 512, B 1023, A 1
    Image image = readBmp(write("ten-bits", bmpBytes(s)));
    EXPECT_EQ(Bytes(image.at(0, 0), image.at(0, 0) + 4), (Bytes{0, 128, 255, 85}));
}

BmpSpec paletted(std::uint32_t colours, const Bytes& indexRows) {
    BmpSpec s;
    s.width = 3, s.height = 2, s.bits = 8, s.coloursUsed = colours, s.rows = indexRows;
    for (std::uint32_t i = 0; i < (colours ? colours : 256); ++i)
        s.palette.insert(s.palette.end(), {std::uint8_t(i), std::uint8_t(2 * i), std::uint8_t(3 * i), 0x55});
    return s;
}

TEST(ReadBmp, PalettedWithAShortOrAFullPalette) {
    // Index rows padded to 4 bytes, bottom row first.
    Bytes rows{2, 1, 0, 0xEE, 0, 0, 1, 0xEE};
    std::vector<Bytes> top{{0, 0, 0, 255}, {0, 0, 0, 255}, {3, 2, 1, 255}};
    std::vector<Bytes> bottom{{6, 4, 2, 255}, {3, 2, 1, 255}, {0, 0, 0, 255}};
    expectTexels(readBmp(write("pal3", bmpBytes(paletted(3, rows)))), {top, bottom});
    rows[0] = 200;
    bottom[0] = {std::uint8_t(600 % 256), 144, 200, 255};
    expectTexels(readBmp(write("pal256", bmpBytes(paletted(0, rows)))), {top, bottom});
}

TEST(ReadBmp, PixelsAfterAGapAreFoundFromTheOffset) {
    BmpSpec s = rgb(24, 2, stored({kBottom, kTop}, 3));
    s.pixelOffset = 200;
    expectTexels(readBmp(write("gap", bmpBytes(s))), {kTop, kBottom});
}

void expectRefused(const std::string& name, const Bytes& bytes, const std::string& what) {
    std::string path = write(name, bytes);
    EXPECT_EQ(errorMessage([&] { readBmp(path); }, ExitCode::BadInput), path + ": " + what) << name;
}

TEST(ReadBmp, DamagedHeadersAreRefused) {
    Bytes good = bmpBytes(rgb(24, 2, stored({kBottom, kTop}, 3)));
    expectRefused("short-file-header", Bytes(good.begin(), good.begin() + 10),
                  "truncated BMP header: the file ends at byte 10");
    expectRefused("short-info-header", Bytes(good.begin(), good.begin() + 40),
                  "truncated BMP header: the file ends at byte 40");
    Bytes notBmp = good;
    notBmp[1] = 'A';
    expectRefused("not-bmp", notBmp, "not a BMP file");
    BmpSpec s = rgb(24, 2, {});
    s.headerSize = 12;
    expectRefused("core-header", bmpBytes(s),
                  "unsupported BMP header of 12 bytes (phong reads BITMAPINFOHEADER (40), V4 (108), V5 (124))");
    s = rgb(16, 2, {});
    expectRefused("depth16", bmpBytes(s), "unsupported BMP depth of 16 bits (phong reads 8, 24 and 32)");
    s = rgb(24, 2, {});
    s.compression = 1;
    expectRefused("rle8", bmpBytes(s), "unsupported BMP compression 1 (phong reads BI_RGB (0) and BI_BITFIELDS (3))");
    s.compression = 3;
    expectRefused("bitfields24", bmpBytes(s), "unsupported BI_BITFIELDS BMP depth of 24 bits (phong reads 32)");
    s = rgb(32, 2, {});
    s.compression = 3, s.masks = {0x00ff0000, 0x00ffff00, 0x000000ff, 0};
    expectRefused("overlap", bmpBytes(s), "BMP colour mask 0x00ffff00 is not one run of bits apart from the others");
    s.masks = {0x00ff0000, 0, 0x000000ff, 0};
    expectRefused("zero-mask", bmpBytes(s), "BMP colour mask 1 is zero");
    s = rgb(24, 2, {});
    s.planes = 2;
    expectRefused("planes", bmpBytes(s), "BMP has 2 planes (must be 1)");
    s = rgb(24, 0, {});
    expectRefused("no-height", bmpBytes(s), "image has no pixels");
    s = rgb(24, 2, {});
    s.width = -3;
    expectRefused("negative-width", bmpBytes(s), "BMP width -3 is negative");
    s.width = 3, s.height = -100000;
    expectRefused("huge", bmpBytes(s),
                  "image is 3x100000 pixels, over the limit of 16384 per side and 67108864 in all");
    s = paletted(257, {});
    expectRefused("palette257", bmpBytes(s), "BMP palette of 257 colours (at most 256)");
}

TEST(ReadBmp, DamagedDataIsRefused) {
    Bytes good = bmpBytes(rgb(24, 2, stored({kBottom, kTop}, 3)));
    expectRefused("short-pixels", Bytes(good.begin(), good.end() - 1),
                  "truncated BMP pixel data: the file ends at byte " + std::to_string(good.size() - 1));
    BmpSpec big = rgb(32, -4096, {1, 2, 3, 4}); // 16384×4096 texels promised, 4 bytes given
    big.width = 16384;
    expectRefused("promises-more", bmpBytes(big), "truncated BMP pixel data: the file ends at byte 58");
    Bytes pal = bmpBytes(paletted(3, {2, 1, 0, 0, 0, 0, 1, 0}));
    expectRefused("short-palette", Bytes(pal.begin(), pal.begin() + 14 + 40 + 5),
                  "truncated BMP palette: the file ends at byte 59");
    expectRefused("index", bmpBytes(paletted(3, {2, 1, 3, 0, 0, 0, 1, 0})),
                  "BMP palette index 3 is outside the palette (entries 0..2)");
    BmpSpec s = rgb(24, 2, stored({kBottom, kTop}, 3));
    s.pixelOffset = 20;
    expectRefused("offset-inside", bmpBytes(s),
                  "BMP pixel data at byte 20 starts inside the headers (they end at byte 54)");
}

TEST(ReadImage, KnowsBmpByItsSignature) {
    fs::path path = testing::freshTempDir("read-image-bmp") / "texture.png"; // a BMP under a PNG's name
    testing::writeBytes(path, bmpBytes(rgb(24, 2, stored({kBottom, kTop}, 3))));
    expectTexels(readImage(path.string()), {kTop, kBottom});
}

} // namespace
} // namespace phong
