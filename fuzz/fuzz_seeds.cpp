// The seed corpora of fuzz_tga, fuzz_bmp and fuzz_webp (and BMP/WebP seeds for fuzz_image),
// written at build time by the tests' own encoders (tests/support/texture_files.hpp) instead
// of being committed or downloaded: one small file per type, depth, row order and packing.
//   fuzz_seeds DIR        writes DIR/{tga,bmp,webp,image}/*
#include "image/texture_formats.hpp"
#include "support/texture_files.hpp"

#include <cstdio>
#include <filesystem>
#include <string>

namespace {

using namespace phong::testing;
namespace fs = std::filesystem;

phong::Image picture(int width, int height) {
    phong::Image image(width, height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = std::uint8_t(i < 16 ? 9 : i * 41 + 7);
    return image;
}

void writeTgaSeeds(const fs::path& dir) {
    const phong::Image image = picture(4, 3);
    writeBytes(dir / "raw32.tga", tgaOf(image, false));
    writeBytes(dir / "rle32.tga", tgaOf(image, true));
    TgaSpec s;
    s.imageType = 2, s.depth = 24, s.descriptor = 0x20, s.width = 2, s.height = 2, s.id = {'s', 'e', 'e', 'd'};
    s.data = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    writeBytes(dir / "raw24-top.tga", tgaBytes(s));
    s.imageType = 3, s.depth = 8, s.id = {}, s.data = {0, 80, 160, 240};
    writeBytes(dir / "grey.tga", tgaBytes(s));
    s.imageType = 11, s.data = {0x81, 80, 0x01, 160, 240};
    writeBytes(dir / "grey-rle.tga", tgaBytes(s));
    s.imageType = 1, s.mapType = 1, s.mapFirst = 1, s.mapLength = 3, s.mapBits = 24;
    s.map = {10, 20, 30, 40, 50, 60, 70, 80, 90}, s.data = {1, 2, 3, 1};
    writeBytes(dir / "mapped24.tga", tgaBytes(s));
    s.imageType = 9, s.descriptor = 0x08, s.mapBits = 32, s.map = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120};
    s.data = {0x82, 3, 0x00, 1};
    Bytes footer = tgaBytes(s);
    for (char c : std::string(8, '\0') + "TRUEVISION-XFILE.") footer.push_back(std::uint8_t(c));
    footer.push_back(0);
    writeBytes(dir / "mapped32-rle-footer.tga", footer);
}

void writeBmpSeeds(const fs::path& dir) {
    writeBytes(dir / "v5-bitfields.bmp", bmpOf(picture(3, 2)));
    BmpSpec s;
    s.width = 3, s.height = 2, s.bits = 24;
    s.rows = {1, 2, 3, 4, 5, 6, 7, 8, 9, 0, 0, 0, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0, 0, 0};
    writeBytes(dir / "rgb24.bmp", bmpBytes(s));
    s.height = -2, s.bits = 32, s.headerSize = 108, s.rows = Bytes(24, 0x42);
    writeBytes(dir / "rgb32-v4-top.bmp", bmpBytes(s));
    s.compression = 3, s.headerSize = 40, s.masks = {0xff0000, 0xff00, 0xff, 0};
    writeBytes(dir / "bitfields40.bmp", bmpBytes(s));
    s.masks = {0x3ff00000, 0xffc00, 0x3ff, 0xc0000000}, s.headerSize = 124;
    writeBytes(dir / "bitfields-10bit.bmp", bmpBytes(s));
    s = BmpSpec{};
    s.width = 3, s.height = 2, s.bits = 8, s.coloursUsed = 3, s.palette = Bytes(12, 0x80);
    s.palette[0] = 0, s.rows = {0, 1, 2, 0, 2, 1, 0, 0};
    writeBytes(dir / "paletted.bmp", bmpBytes(s));
    s.pixelOffset = 100;
    writeBytes(dir / "paletted-gap.bmp", bmpBytes(s));
}

void writeWebpSeeds(const fs::path& dir) {
    if (!phong::webpSupported()) return;
    writeBytes(dir / "lossless.webp", webpOf(picture(5, 4)));
    phong::Image opaque = picture(16, 16);
    for (std::size_t i = 3; i < opaque.pixels.size(); i += 4) opaque.pixels[i] = 255;
    writeBytes(dir / "lossless-opaque.webp", webpOf(opaque));
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: fuzz_seeds DIR\n");
        return 2;
    }
    const fs::path root = argv[1];
    for (const char* name : {"tga", "bmp", "webp", "image"}) fs::create_directories(root / name);
    writeTgaSeeds(root / "tga");
    writeBmpSeeds(root / "bmp");
    writeWebpSeeds(root / "webp");
    writeBytes(root / "image" / "v5.bmp", bmpOf(picture(3, 2)));
    if (phong::webpSupported()) writeBytes(root / "image" / "lossless.webp", webpOf(picture(3, 2)));
    return 0;
}
