// Tests of readPng / writePng / readImage. The PNGs read here are written by libpng in the test
// itself (every colour type and bit depth), so that the reader is checked against the format,
// not against our own writer.

#include "image/png.hpp"
#include "support/error_expect.hpp"
#include "support/image_expect.hpp"
#include "support/test_files.hpp"

#include <phong/error.hpp>

#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sys/resource.h>
#include <vector>
#include <zlib.h>

namespace phong {
namespace {

namespace fs = std::filesystem;
using testing::Bytes;
using testing::entries;
using testing::errorMessage;
using testing::readBytes;
using testing::writeBytes;

// A PNG to write: rows of raw samples exactly as they go into the file (packed, big-endian).
struct RawPng {
    int width = 1;
    int height = 1;
    int bitDepth = 8;
    int colourType = PNG_COLOR_TYPE_RGB;
    Bytes rows; // height rows of png rowbytes each
    std::vector<png_color> palette;
    Bytes paletteAlpha;                       // tRNS for palette images
    const png_color_16* trnsColour = nullptr; // tRNS for grey/RGB images
    bool interlaced = false;
};

bool writeRaw(const RawPng& spec, std::FILE* file) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, file);
    png_set_IHDR(png, info, png_uint_32(spec.width), png_uint_32(spec.height), spec.bitDepth, spec.colourType,
                 spec.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (!spec.palette.empty()) png_set_PLTE(png, info, spec.palette.data(), int(spec.palette.size()));
    if (!spec.paletteAlpha.empty() || spec.trnsColour)
        png_set_tRNS(png, info, spec.paletteAlpha.empty() ? nullptr : spec.paletteAlpha.data(),
                     int(spec.paletteAlpha.size()), spec.trnsColour);
    png_write_info(png, info);
    std::size_t rowBytes = spec.rows.size() / std::size_t(spec.height);
    std::vector<png_bytep> rows;
    for (int y = 0; y < spec.height; ++y) rows.push_back(const_cast<png_bytep>(&spec.rows[std::size_t(y) * rowBytes]));
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

fs::path writeRawPng(const fs::path& path, const RawPng& spec) {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    EXPECT_NE(file, nullptr);
    EXPECT_TRUE(writeRaw(spec, file));
    std::fclose(file);
    return path;
}

Image noise(int width, int height, unsigned seed) {
    Image image(width, height);
    for (auto& byte : image.pixels) byte = std::uint8_t((seed = seed * 1103515245u + 12345u) >> 16);
    return image;
}

struct ColourCase {
    const char* name;
    RawPng png;
    Bytes expected; // RGBA8, one row
};

const png_color_16 kGreyKey{0, 0, 0, 0, 128}; // grey 128 is transparent
const png_color_16 kRgbKey{0, 1, 2, 3, 0};    // RGB (1,2,3) is transparent

std::vector<ColourCase> colourCases() {
    const std::vector<png_color> palette{{10, 20, 30}, {40, 50, 60}, {70, 80, 90}, {250, 251, 252}};
    auto grey = [](int depth, int width, Bytes row) { return RawPng{width, 1, depth, PNG_COLOR_TYPE_GRAY, row}; };
    auto pal = [&](int depth, int width, Bytes row, Bytes alpha) {
        std::vector<png_color> entries(palette.begin(), palette.begin() + std::min(4, 1 << depth));
        return RawPng{width, 1, depth, PNG_COLOR_TYPE_PALETTE, row, entries, alpha};
    };
    // One case per row; the expected RGBA8 values, four per pixel.
    return {
        {"grey1", grey(1, 8, {0xB2}), {255, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255,
                                       0,   0,   0,   255, 0, 0, 0, 255, 255, 255, 255, 255, 0,   0,   0,   255}},
        {"grey2", grey(2, 4, {0x1B}), {0, 0, 0, 255, 85, 85, 85, 255, 170, 170, 170, 255, 255, 255, 255, 255}},
        {"grey4", grey(4, 2, {0x7A}), {119, 119, 119, 255, 170, 170, 170, 255}},
        {"grey8", grey(8, 3, {0, 128, 255}), {0, 0, 0, 255, 128, 128, 128, 255, 255, 255, 255, 255}},
        {"grey16", grey(16, 2, {0x12, 0xFF, 0xFF, 0x80}), {0x12, 0x12, 0x12, 255, 0xFF, 0xFF, 0xFF, 255}},
        {"grey8+tRNS",
         RawPng{2, 1, 8, PNG_COLOR_TYPE_GRAY, {0, 128}, {}, {}, &kGreyKey},
         {0, 0, 0, 255, 128, 128, 128, 0}},
        {"greyAlpha8",
         RawPng{2, 1, 8, PNG_COLOR_TYPE_GRAY_ALPHA, {10, 20, 200, 0}},
         {10, 10, 10, 20, 200, 200, 200, 0}},
        {"greyAlpha16",
         RawPng{1, 1, 16, PNG_COLOR_TYPE_GRAY_ALPHA, {0x12, 0x34, 0xAB, 0xCD}},
         {0x12, 0x12, 0x12, 0xAB}},
        {"palette1", pal(1, 4, {0xA0}, {}), {40, 50, 60, 255, 10, 20, 30, 255, 40, 50, 60, 255, 10, 20, 30, 255}},
        {"palette2", pal(2, 4, {0x1B}, {}), {10, 20, 30, 255, 40, 50, 60, 255, 70, 80, 90, 255, 250, 251, 252, 255}},
        {"palette4", pal(4, 2, {0x31}, {}), {250, 251, 252, 255, 40, 50, 60, 255}},
        {"palette8+tRNS", pal(8, 3, {0, 1, 3}, {0, 128}), {10, 20, 30, 0, 40, 50, 60, 128, 250, 251, 252, 255}},
        {"rgb8", RawPng{2, 1, 8, PNG_COLOR_TYPE_RGB, {1, 2, 3, 250, 251, 252}}, {1, 2, 3, 255, 250, 251, 252, 255}},
        {"rgb16", RawPng{1, 1, 16, PNG_COLOR_TYPE_RGB, {1, 2, 3, 4, 5, 6}}, {1, 3, 5, 255}},
        {"rgb8+tRNS",
         RawPng{2, 1, 8, PNG_COLOR_TYPE_RGB, {1, 2, 3, 1, 2, 4}, {}, {}, &kRgbKey},
         {1, 2, 3, 0, 1, 2, 4, 255}},
        {"rgba8", RawPng{1, 1, 8, PNG_COLOR_TYPE_RGBA, {9, 8, 7, 6}}, {9, 8, 7, 6}},
        {"rgba16", RawPng{1, 1, 16, PNG_COLOR_TYPE_RGBA, {9, 0, 8, 0, 7, 0, 6, 0xFF}}, {9, 8, 7, 6}},
    };
}

TEST(ReadPng, EveryColourTypeAndBitDepthBecomesExactRgba8) {
    fs::path dir = testing::freshTempDir("png-colour-types");
    for (const ColourCase& c : colourCases()) {
        SCOPED_TRACE(c.name);
        Image image = readPng(writeRawPng(dir / (std::string(c.name) + ".png"), c.png).string());
        EXPECT_EQ(image.width, c.png.width);
        EXPECT_EQ(image.height, 1);
        EXPECT_EQ(image.pixels, c.expected);
    }
}

// png_set_strip_16 drops the low byte: 0x12FF becomes 0x12, not the rounded 0x13.
TEST(ReadPng, SixteenBitSamplesKeepTheirHighByteWithoutRounding) {
    fs::path dir = testing::freshTempDir("png-strip16");
    RawPng spec{2, 1, 16, PNG_COLOR_TYPE_GRAY, {0x12, 0xFF, 0x00, 0xFF}};
    Image image = readPng(writeRawPng(dir / "g16.png", spec).string());
    EXPECT_EQ(image.pixels, (Bytes{0x12, 0x12, 0x12, 255, 0, 0, 0, 255}));
}

TEST(ReadPng, RowsComeTopFirstAndInterlacingIsUndone) {
    fs::path dir = testing::freshTempDir("png-interlace");
    RawPng spec{9, 7, 8, PNG_COLOR_TYPE_RGB};
    for (int y = 0; y < spec.height; ++y)
        for (int x = 0; x < spec.width; ++x)
            spec.rows.insert(spec.rows.end(), {Bytes::value_type(x), Bytes::value_type(y), 77});
    for (bool interlaced : {false, true}) {
        spec.interlaced = interlaced;
        Image image = readPng(writeRawPng(dir / "grid.png", spec).string());
        ASSERT_EQ(image.width, 9);
        ASSERT_EQ(image.height, 7);
        EXPECT_EQ(image.at(5, 0)[0], 5);
        EXPECT_EQ(image.at(5, 0)[1], 0); // row 0 of the file is row 0 of the image: the top
        EXPECT_EQ(image.at(8, 6)[0], 8);
        EXPECT_EQ(image.at(8, 6)[1], 6);
        EXPECT_EQ(image.at(8, 6)[2], 77);
        EXPECT_EQ(image.at(8, 6)[3], 255);
    }
}

void appendBe32(Bytes& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(Bytes::value_type(v >> shift));
}

void appendChunk(Bytes& out, const char* type, const Bytes& data) {
    appendBe32(out, std::uint32_t(data.size()));
    Bytes typed(type, type + 4);
    typed.insert(typed.end(), data.begin(), data.end());
    out.insert(out.end(), typed.begin(), typed.end());
    appendBe32(out, std::uint32_t(crc32(0, typed.data(), uInt(typed.size()))));
}

// A PNG whose IHDR claims `width`×`height`, followed by a tiny IDAT: enough for png_read_info.
Bytes pngHeaderClaiming(std::uint32_t width, std::uint32_t height) {
    Bytes out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    Bytes ihdr;
    appendBe32(ihdr, width);
    appendBe32(ihdr, height);
    ihdr.insert(ihdr.end(), {8, PNG_COLOR_TYPE_RGBA, 0, 0, 0});
    appendChunk(out, "IHDR", ihdr);
    appendChunk(out, "IDAT", {0x78, 0x9C});
    return out;
}

TEST(ReadPng, OversizeHeaderIsRejectedBeforeAnyPixelIsAllocated) {
    fs::path dir = testing::freshTempDir("png-oversize");
    fs::path huge = dir / "huge.png";
    writeBytes(huge, pngHeaderClaiming(100000, 100000)); // 40 GB of RGBA8 if we believed it
    EXPECT_EQ(errorMessage([&] { readPng(huge.string()); }, ExitCode::BadInput),
              huge.string() + ": image is 100000x100000 pixels, over the limit of 16384 per side and 67108864 in all");
    fs::path many = dir / "many.png"; // each side allowed, the pixel count is not
    writeBytes(many, pngHeaderClaiming(10000, 10000));
    EXPECT_EQ(errorMessage([&] { readPng(many.string()); }, ExitCode::BadInput),
              many.string() + ": image is 10000x10000 pixels, over the limit of 16384 per side and 67108864 in all");
}

TEST(ReadPng, TruncatedOrCorruptFileIsAnInputErrorWithLibpngsReason) {
    fs::path dir = testing::freshTempDir("png-truncated");
    fs::path good = dir / "good.png";
    writePng(noise(32, 32, 7), good.string());
    Bytes bytes = readBytes(good);

    fs::path truncated = dir / "truncated.png";
    writeBytes(truncated, Bytes(bytes.begin(), bytes.begin() + std::ptrdiff_t(bytes.size() / 2)));
    EXPECT_EQ(errorMessage([&] { readPng(truncated.string()); }, ExitCode::BadInput),
              truncated.string() + ": invalid PNG: unexpected end of file");

    fs::path corrupt = dir / "corrupt.png";
    Bytes damaged = bytes;
    damaged[29] ^= 0xFF; // IHDR's CRC (bytes 29..32, after signature, length, type and 13 data bytes)
    writeBytes(corrupt, damaged);
    EXPECT_EQ(errorMessage([&] { readPng(corrupt.string()); }, ExitCode::BadInput),
              corrupt.string() + ": invalid PNG: IHDR: CRC error");
    damaged = bytes;
    damaged[60] ^= 0xFF; // compressed pixels: zlib's checksum catches it before the chunk CRC
    writeBytes(corrupt, damaged);
    EXPECT_EQ(errorMessage([&] { readPng(corrupt.string()); }, ExitCode::BadInput),
              corrupt.string() + ": invalid PNG: IDAT: incorrect data check");

    fs::path text = dir / "text.png";
    writeBytes(text, Bytes{'h', 'e', 'l', 'l', 'o'});
    EXPECT_EQ(errorMessage([&] { readPng(text.string()); }, ExitCode::BadInput), text.string() + ": not a PNG file");
}

TEST(ReadPng, MissingFileOrFolderIsAnInputError) {
    fs::path dir = testing::freshTempDir("png-missing");
    std::string missing = (dir / "nope.png").string();
    EXPECT_EQ(errorMessage([&] { readPng(missing); }, ExitCode::BadInput),
              missing + ": cannot open: No such file or directory");
    EXPECT_EQ(errorMessage([&] { readPng(dir.string()); }, ExitCode::BadInput),
              dir.string() + ": cannot open: Is a directory");
}

TEST(WritePng, RoundTripsExactlyAndReplacesAnExistingFile) {
    fs::path dir = testing::freshTempDir("png-roundtrip");
    std::string target = (dir / "out.png").string();
    writeBytes(target, Bytes{'o', 'l', 'd'});
    Image image = noise(13, 7, 42);
    writePng(image, target);
    Image back = readPng(target);
    EXPECT_EQ(back.width, 13);
    EXPECT_EQ(back.height, 7);
    EXPECT_EQ(back.pixels, image.pixels);
    EXPECT_EQ(entries(dir), (std::set<std::string>{"out.png"})); // no temporary left over
}

TEST(WritePng, MissingFolderOrFileAsFolderIsABackendError) {
    fs::path dir = testing::freshTempDir("png-unwritable");
    std::string inMissing = (dir / "missing" / "out.png").string();
    EXPECT_EQ(errorMessage([&] { writePng(noise(2, 2, 1), inMissing); }, ExitCode::Backend),
              "cannot write PNG '" + inMissing + "': No such file or directory");
    writeBytes(dir / "file", Bytes{'x'});
    std::string underFile = (dir / "file" / "out.png").string();
    EXPECT_EQ(errorMessage([&] { writePng(noise(2, 2, 1), underFile); }, ExitCode::Backend),
              "cannot write PNG '" + underFile + "': Not a directory");
    EXPECT_EQ(entries(dir), (std::set<std::string>{"file"}));
}

// The rename is the only step that touches the target: when it fails (the target is a
// folder), the folder is as it was and the temporary is gone.
TEST(WritePng, FailedRenameLeavesTargetAndNoTemporary) {
    fs::path dir = testing::freshTempDir("png-rename-fails");
    fs::create_directories(dir / "out.png" / "inside");
    std::string target = (dir / "out.png").string();
    EXPECT_EQ(errorMessage([&] { writePng(noise(4, 4, 3), target); }, ExitCode::Backend),
              "cannot write PNG '" + target + "': Is a directory");
    EXPECT_EQ(entries(dir), (std::set<std::string>{"out.png"}));
    EXPECT_EQ(entries(dir / "out.png"), (std::set<std::string>{"inside"}));
}

// A full disk, simulated with a file-size limit (tests run as root, so permissions cannot make
// a write fail): the old target stays byte for byte, and the half-written temporary is removed.
TEST(WritePng, FailedWriteLeavesExistingTargetByteForByte) {
    fs::path dir = testing::freshTempDir("png-disk-full");
    fs::path target = dir / "out.png";
    writePng(noise(8, 8, 5), target.string());
    Bytes before = readBytes(target);

    rlimit saved{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
    auto previousHandler = std::signal(SIGXFSZ, SIG_IGN); // else exceeding the limit kills the process
    rlimit small = saved;
    small.rlim_cur = 1024;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string message = errorMessage([&] { writePng(noise(256, 256, 9), target.string()); }, ExitCode::Backend);
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previousHandler);

    EXPECT_EQ(message, "cannot write PNG '" + target.string() + "': File too large");
    EXPECT_EQ(readBytes(target), before);
    EXPECT_EQ(entries(dir), (std::set<std::string>{"out.png"}));
}

TEST(WritePng, EmptyImageIsRefused) {
    fs::path dir = testing::freshTempDir("png-empty");
    std::string target = (dir / "out.png").string();
    EXPECT_EQ(errorMessage([&] { writePng(Image{}, target); }, ExitCode::Backend),
              "cannot write PNG '" + target + "': the image is empty or its pixel buffer does not match its size");
    EXPECT_TRUE(entries(dir).empty());
}

TEST(ReadImage, ChoosesTheReaderFromTheSignatureNotTheName) {
    fs::path dir = testing::freshTempDir("read-image");
    fs::path png = dir / "picture.jpg"; // a PNG under a JPEG's name
    writePng(noise(3, 2, 11), png.string());
    EXPECT_EQ(readImage(png.string()).pixels, noise(3, 2, 11).pixels);

    fs::path text = dir / "notes.png";
    writeBytes(text, Bytes{'G', 'I', 'F', '8', '9', 'a'});
    EXPECT_EQ(errorMessage([&] { readImage(text.string()); }, ExitCode::BadInput),
              text.string() + ": not a PNG, JPEG, BMP, WebP or TGA image (a TGA file is known by its .tga name)");
    fs::path empty = dir / "empty.png";
    writeBytes(empty, Bytes{});
    EXPECT_EQ(errorMessage([&] { readImage(empty.string()); }, ExitCode::BadInput),
              empty.string() + ": not a PNG, JPEG, BMP, WebP or TGA image (a TGA file is known by its .tga name)");
    std::string missing = (dir / "missing.png").string();
    EXPECT_EQ(errorMessage([&] { readImage(missing); }, ExitCode::BadInput),
              missing + ": cannot open: No such file or directory");
}

} // namespace
} // namespace phong
