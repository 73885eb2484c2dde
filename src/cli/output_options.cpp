// The output options: consumes -o, --bit-depth and --quality as given; produces the format
// and the writer's options, or a usageError (exit 2) naming the option that cannot apply.
#include "cli/output_options.hpp"

#include <phong/error.hpp>

namespace phong::cli {

void addOutputOptions(CLI::App& app, OutputOptions& o, const std::string& what, bool floatColour) {
    std::string formats = floatColour ? ".png, .jpg/.jpeg, .exr (float, unclamped)" : ".png, .jpg/.jpeg";
    app.add_option("-o,--output", o.path,
                   what + ", written atomically; the extension picks the format: " + formats +
                       "; - writes PNG to stdout")
        ->capture_default_str();
    app.add_option("--quality", o.quality, "JPEG quality 1..100 [92]; only with -o *.jpg");
    if (floatColour) app.add_option("--bit-depth", o.bitDepth, "PNG bits per channel, 8|16 [8]; only with -o *.png");
}

ImageFormat checkOutput(const OutputOptions& o, std::span<const ImageFormat> accepted) {
    if (o.quality && (*o.quality < 1 || *o.quality > 100))
        throw usageError("--quality: expected 1..100, got " + std::to_string(*o.quality));
    if (o.bitDepth && *o.bitDepth != 8 && *o.bitDepth != 16)
        throw usageError("--bit-depth: expected 8|16, got " + std::to_string(*o.bitDepth));
    ImageFormat format = imageFormatFor("-o", o.path, accepted);
    if (o.quality && format != ImageFormat::Jpeg)
        throw usageError("--quality: applies to JPEG only; -o '" + o.path + "' is not .jpg/.jpeg");
    if (o.bitDepth && format != ImageFormat::Png)
        throw usageError("--bit-depth: applies to PNG only; -o '" + o.path + "' is " +
                         (format == ImageFormat::Exr ? "EXR, always 32-bit float" : "JPEG, always 8-bit"));
    return format;
}

ImageWriteOptions writeOptions(const OutputOptions& o) {
    ImageWriteOptions w;
    if (o.bitDepth) w.bitDepth = *o.bitDepth;
    if (o.quality) w.quality = *o.quality;
    return w;
}

bool needsFloatColour(const OutputOptions& o, ImageFormat format) {
    return format == ImageFormat::Exr || (format == ImageFormat::Png && o.bitDepth == 16);
}

} // namespace phong::cli
