// OpenEXR output of float images, for `render --aov-format exr`: the per-term values exactly,
// unclamped and unquantized.
//
// Consumes: width × height RGBA floats, top row first.
// Produces: a scanline EXR with 32-bit float R, G, B, A channels, written atomically.
#pragma once

#include <string>
#include <vector>

namespace phong {

// Throws backendError (exit 4) when the file cannot be written.
void writeExr(const std::string& path, int width, int height, const std::vector<float>& rgba);

// For tests: the R, G, B, A floats of an EXR (any channel missing reads as 0). Throws inputError.
std::vector<float> readExr(const std::string& path, int& width, int& height);

} // namespace phong
