// The palette of a GIF animation: consumes every RGBA8 frame of it; produces up to 256
// colours chosen for those frames by median cut (Heckbert 1982) over a 5-bit-per-channel
// histogram — each box split at the count-weighted median of its widest channel, the box
// with the largest squared error first — and the frames mapped to it, nearest colour per
// pixel or with Floyd–Steinberg error diffusion.
#pragma once

#include <phong/image.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace phong {

struct GifPalette {
    std::vector<std::array<std::uint8_t, 3>> colours; // 1..256 entries
    std::vector<std::int16_t> nearest;                // per 24-bit RGB: the nearest entry once looked up, else −1
};

// The palette for `frames` (all of one animation). At most `maxColours` (2..256) entries.
GifPalette medianCutPalette(std::span<const Image> frames, int maxColours = 256);

// `frame`'s pixels as palette indices, top row first (`palette` remembers what it looked up).
std::vector<std::uint8_t> mapToPalette(const Image& frame, GifPalette& palette, bool dither);

} // namespace phong
