// Image comparison: the metrics the tests and `bench` quote (PSNR, per-channel LSB histogram).
#pragma once

#include <phong/image.hpp>

#include <array>
#include <cstddef>

namespace phong {

struct Comparison {
    double psnr = 0.0;                   // dB over RGB, +infinity when identical
    int maxDiff = 0;                     // largest |a − b| over every RGB channel
    std::array<std::size_t, 256> histogram{}; // pixels by their largest RGB channel difference
    std::size_t pixels = 0;

    // Fraction of pixels whose every RGB channel differs by at most `lsb`.
    double fractionWithin(int lsb) const;
};

// Both images must have the same size (throws std::invalid_argument otherwise).
Comparison compare(const Image& a, const Image& b);

// A heat map of |a − b| (black = equal, blue → red = larger), for failing tests to write.
Image diffImage(const Image& a, const Image& b);

} // namespace phong
