// `-o FILE` and the options that only some formats take (`--bit-depth`, `--quality`), shared
// by the commands that write one picture. The rules (README "Output formats"): the extension
// picks the format; an option the chosen format cannot use is a usage error, not ignored.
#pragma once

#include "image/image_writer.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <span>
#include <string>

namespace phong::cli {

struct OutputOptions {
    std::string path;
    std::optional<int> bitDepth; // PNG: 8 or 16
    std::optional<int> quality;  // JPEG: 1..100
};

// Registers -o/--output (default `path`), --quality and, where `floatColour` (the command
// can hand over the unclamped colour: `render`), --bit-depth; `accepted` goes into the help.
void addOutputOptions(CLI::App& app, OutputOptions& options, const std::string& what, bool floatColour);

// The format of options.path, with --bit-depth and --quality checked against it (usageError).
ImageFormat checkOutput(const OutputOptions& options, std::span<const ImageFormat> accepted);

ImageWriteOptions writeOptions(const OutputOptions& options);

// Whether the picture must come from the float colour: EXR, or PNG at 16 bits.
bool needsFloatColour(const OutputOptions& options, ImageFormat format);

} // namespace phong::cli
