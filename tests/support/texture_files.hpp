// Test support: texture files built byte by byte in the test itself — TGA and BMP field by
// field (so that a test can write any header, good or damaged), and whole RGBA8 Images as
// TGA, BMP and lossless WebP (the last through libwebp's encoder) for equality tests. The
// fuzzers' seed corpora are written by the same functions (fuzz/fuzz_seeds.cpp).
#pragma once

#include "support/test_files.hpp"

#include <phong/image.hpp>

#include <array>
#include <cstdint>

namespace phong::testing {

// A TGA: the 18-byte header's fields, then the image ID, the colour map and the pixel data as given.
struct TgaSpec {
    std::uint8_t imageType = 2; // 1/2/3 colour-mapped/true colour/grey, +8 RLE
    std::uint8_t depth = 32;
    std::uint8_t descriptor = 0x28; // bit 5 top-down, bit 4 right-to-left, bits 0-3 alpha bits
    std::uint8_t mapType = 0;
    std::uint16_t mapFirst = 0, mapLength = 0;
    std::uint8_t mapBits = 0;
    std::uint16_t width = 1, height = 1;
    Bytes id, map, data;
};
Bytes tgaBytes(const TgaSpec& spec);

// A BMP: BITMAPFILEHEADER, an info header of `headerSize` bytes (40, 108, 124 or anything,
// for damage), the three masks after a 40-byte header when compression is BI_BITFIELDS (3),
// the palette and the rows as given (already padded).
struct BmpSpec {
    std::int32_t width = 1, height = 1; // height < 0: top-down
    std::uint16_t planes = 1, bits = 24;
    std::uint32_t compression = 0, headerSize = 40, coloursUsed = 0;
    std::array<std::uint32_t, 4> masks{}; // R, G, B, A
    Bytes palette, rows;
    std::int64_t pixelOffset = -1; // -1: right after the headers and the palette
};
Bytes bmpBytes(const BmpSpec& spec);

// `image` as a 32-bit BGRA TGA (8 alpha bits), bottom-up; RLE packets where `rle`.
Bytes tgaOf(const Image& image, bool rle);
// `image` as a 32-bit BI_BITFIELDS BMP with a V5 header and an alpha mask, bottom-up.
Bytes bmpOf(const Image& image);
// `image` as a lossless WebP; empty where phong was built without libwebp.
Bytes webpOf(const Image& image);

} // namespace phong::testing
