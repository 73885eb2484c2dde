// The texture readers beyond PNG and JPEG (png.hpp): TGA and BMP, phong's own strict readers,
// and WebP through libwebp. readImage (png.hpp) chooses among all of them; each reader checks
// the size from the header before decoding and throws inputError (exit 3) with one line.
#pragma once

#include <phong/image.hpp>

#include <string>

namespace phong {

// TGA types 1/2/3 and their RLE forms 9/10/11 (tga.cpp lists what is read) → RGBA8.
Image readTga(const std::string& path);
// BMP: BITMAPINFOHEADER/V4/V5, 8-bit paletted, 24/32-bit BI_RGB, 32-bit BI_BITFIELDS → RGBA8.
Image readBmp(const std::string& path);
// Still WebP, lossy or lossless → RGBA8; without libwebp at build time, an inputError saying so.
Image readWebp(const std::string& path);
// libwebp was found when phong was configured; its run-time version for `phong doctor`, or
// "absent (…)" without it.
bool webpSupported();
std::string webpVersion();

} // namespace phong
