// Image: an RGBA8 picture, top row first — what every back end returns and every PNG holds.
#pragma once

#include <cstdint>
#include <vector>

namespace phong {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels; // width * height * 4 bytes, RGBA, row 0 is the top row

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h) * 4, 0) {}

    std::uint8_t* at(int x, int y) { return &pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4]; }
    const std::uint8_t* at(int x, int y) const {
        return &pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
    }
    bool empty() const { return width == 0 || height == 0; }
    // Makes the image w × h, keeping its storage when the byte count is unchanged (the pixels
    // are then left as they were: for producers that write every pixel).
    void resize(int w, int h) {
        width = w, height = h;
        pixels.resize(std::size_t(w) * std::size_t(h) * 4);
    }
};

// FloatImage: an RGBA float picture, top row first — the per-term images (`render --aov`) of
// either back end, before any quantization.
struct FloatImage {
    int width = 0, height = 0;
    std::vector<float> rgba; // width · height · 4, top row first
    const float* at(int x, int y) const { return &rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4]; }
};

} // namespace phong
