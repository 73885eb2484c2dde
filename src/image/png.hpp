// PNG (libpng) and JPEG (libjpeg-turbo) reading, and atomic PNG writing.
// Readers check the image size from the header before decoding anything.
#pragma once

#include <phong/image.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace phong {

// Largest texture side and texel count a reader accepts (a limit, not a format rule).
inline constexpr int kMaxTextureSide = 16384;
inline constexpr long long kMaxTexturePixels = 64LL * 1024 * 1024;

// Any PNG colour type and bit depth → RGBA8, top row first. Throws inputError (exit 3).
Image readPng(const std::string& path);
// Baseline/progressive JPEG (grey, RGB, CMYK) → RGBA8. Throws inputError (exit 3).
Image readJpeg(const std::string& path);
// Picks the reader by signature (PNG, JPEG, BMP, WebP), TGA by name or footer (read_image.cpp).
Image readImage(const std::string& path);

// Writes a PNG through a temporary file in the same folder + rename: the target is either
// the old file, untouched, or the complete new one. Throws backendError (exit 4) with the
// reason (unwritable folder, full disk, read-only target) and leaves no temporary behind.
void writePng(const Image& image, const std::string& path);
// The bytes writePng writes, in memory (batch jobs gathered to a client; atomic_file.hpp writes them).
std::vector<std::uint8_t> encodePng(const Image& image);

} // namespace phong
