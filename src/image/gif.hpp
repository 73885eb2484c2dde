// Animated GIF through giflib, for `phong turntable -o out.gif`.
//
// Consumes: RGBA8 frames of one size, a frame delay.
// Produces: a looping GIF89a with one fixed global palette — the 6×6×6 colour cube plus 40
//           greys (so the grey background and highlights band less) — written atomically; and,
//           for tests, the frames of a GIF decoded back to RGBA8.
#pragma once

#include <phong/image.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace phong {

class GifWriter {
public:
    // `delayCentiseconds`: GIF's unit (1/100 s); 100 / fps rounded, at least 2 (browsers
    // slow frames of 0 or 1 down to 10).
    GifWriter(int width, int height, int delayCentiseconds);
    ~GifWriter();
    GifWriter(const GifWriter&) = delete;
    GifWriter& operator=(const GifWriter&) = delete;

    void addFrame(const Image& frame); // throws std::invalid_argument for another size
    // Encodes and writes the file atomically; throws backendError (exit 4).
    void finish(const std::string& path);

private:
    int width_, height_, delay_;
    std::vector<std::vector<std::uint8_t>> frames_; // palette indices, top row first
};

// The palette index of an RGB colour (nearest of the cube and the grey ramp).
std::uint8_t gifPaletteIndex(std::uint8_t r, std::uint8_t g, std::uint8_t b);

struct GifAnimation {
    int width = 0, height = 0;
    std::vector<Image> frames;
    std::vector<int> delays; // centiseconds per frame
    bool loops = false;      // has the NETSCAPE2.0 looping extension
};

// Decodes every frame (each a full-size image: phong writes no partial frames). Throws
// inputError (exit 3).
GifAnimation readGif(const std::string& path);

} // namespace phong
