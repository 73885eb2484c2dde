// Animated GIF through giflib, for `phong turntable -o out.gif`.
//
// Consumes: RGBA8 frames of one size, a frame delay.
// Produces: a looping GIF89a with one global palette made for the animation's own colours
//           (median cut, gif_palette.hpp), optionally Floyd–Steinberg dithered, written
//           atomically; and, for tests, the frames of a GIF decoded back to RGBA8.
// GIF stores a frame's delay in whole centiseconds: 12 fps (8.33 cs) is stored as 8 cs, i.e.
// plays at 12.5 fps (gifDelayFor says what a rate becomes).
#pragma once

#include <phong/image.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace phong {

class GifWriter {
public:
  // `delayCentiseconds`: GIF's unit (1/100 s), at least 2 (browsers slow frames of 0 or 1
  // down to 10). `dither`: Floyd–Steinberg error diffusion onto the palette.
  GifWriter(int width, int height, int delayCentiseconds, bool dither = false);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  void addFrame(const Image& frame); // throws std::invalid_argument for another size
  // Encodes and writes the file atomically; throws backendError (exit 4).
  void finish(const std::string& path);

private:
    int width_, height_, delay_;
    bool dither_;
    std::vector<Image> frames_; // kept until finish: the palette is the whole animation's
};

// The delay GIF can store for `fps`: 100 / fps centiseconds rounded, at least 2.
int gifDelayFor(double fps);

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
