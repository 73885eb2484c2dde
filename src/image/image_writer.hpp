// Output files chosen by name, for `render`, `compare`, `view --screenshot` and the frames of
// `turntable`: the extension says the format (README "Output formats").
//
// Consumes: an RGBA8 Image, or a FloatImage (the unclamped colour) for the formats that keep
//           more than 8 bits, and the name given to -o.
// Produces: PNG (8-bit, or 16-bit), JPEG (quality 1..100, alpha dropped) or OpenEXR (32-bit
//           float RGBA, unclamped), each written atomically; "-" writes PNG to standard output.
#pragma once

#include <phong/image.hpp>

#include <span>
#include <string>
#include <string_view>

namespace phong {

enum class ImageFormat { Png, Jpeg, Exr };

struct ImageWriteOptions {
    int bitDepth = 8; // PNG: 8 or 16
    int quality = 92; // JPEG: 1..100 (libjpeg's scale; 92 shows no blocks on the brick texture)
};

// The format `path` asks for: ".png", ".jpg"/".jpeg", ".exr" (any case), or "-" for PNG on
// standard output. A name with another extension, or none, or a format not in `accepted`, is
// a usageError (exit 2) naming `flag` and the accepted extensions.
ImageFormat imageFormatFor(std::string_view flag, const std::string& path, std::span<const ImageFormat> accepted);

// "-": standard output.
inline bool isStandardOutput(const std::string& path) { return path == "-"; }

// Writes an 8-bit image as PNG (8-bit) or JPEG; throws backendError (exit 4), leaving the
// target as it was. Standard output that is a terminal is refused (usageError): PNG bytes
// would garble it.
void writeImage(const Image& image, const std::string& path, ImageFormat format, const ImageWriteOptions& options);

// Writes the float colour: EXR as it is; PNG at options.bitDepth (clamped to [0,1], rounded);
// JPEG through the 8-bit form.
void writeImage(const FloatImage& image, const std::string& path, ImageFormat format, const ImageWriteOptions& options);

// clamp(v, 0, 1) → unorm8 for every channel (the 8-bit form of a float colour).
Image toImage8(const FloatImage& image);

} // namespace phong
