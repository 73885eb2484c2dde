// Image comparison for tests and `bench`.
//
// Consumes: two RGBA8 images of the same size (alpha is not compared: every covered pixel
//           has alpha 1, and the metrics are about colour).
// Produces: PSNR, the largest channel difference, a histogram of per-pixel differences, and
//           a heat-map image of where the two differ.

#include "image/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace phong {
namespace {

void requireSameSize(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("compare: images are " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                                    " and " + std::to_string(b.width) + "x" + std::to_string(b.height));
    std::size_t bytes = std::size_t(a.width) * std::size_t(a.height) * 4;
    if (a.pixels.size() != bytes || b.pixels.size() != bytes)
        throw std::invalid_argument("compare: pixel buffer does not match the image size");
}

// The largest |a − b| over R, G and B of pixel `i`.
int pixelDiff(const Image& a, const Image& b, std::size_t i) {
    int d = 0;
    for (std::size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.pixels[i * 4 + c]) - int(b.pixels[i * 4 + c])));
    return d;
}

struct Rgb {
    float r, g, b;
};

// The heat ramp, on t = log2(1 + d) / 8 so that d = 1 already sits an eighth of the way up
// (clearly blue), and d = 255 reaches its top (yellow).
Rgb heat(int d) {
    static constexpr struct {
        float t;
        Rgb colour;
    } stops[] = {
        {0.0f, {0, 0, 0}},       // equal
        {0.125f, {0, 0, 200}},   // 1 LSB
        {0.375f, {160, 0, 200}}, // 7 LSB
        {0.625f, {255, 0, 0}},   // 31 LSB
        {1.0f, {255, 255, 0}},   // 255 LSB
    };
    float t = std::log2(1.0f + float(d)) / 8.0f;
    for (std::size_t i = 1; i < std::size(stops); ++i) {
        if (t > stops[i].t) continue;
        float f = (t - stops[i - 1].t) / (stops[i].t - stops[i - 1].t);
        const Rgb& lo = stops[i - 1].colour;
        const Rgb& hi = stops[i].colour;
        return {lo.r + (hi.r - lo.r) * f, lo.g + (hi.g - lo.g) * f, lo.b + (hi.b - lo.b) * f};
    }
    return stops[std::size(stops) - 1].colour;
}

} // namespace

double Comparison::fractionWithin(int lsb) const {
    if (pixels == 0) return 1.0;
    if (lsb < 0) return 0.0;
    std::size_t within = 0;
    for (int d = 0; d <= std::min(lsb, 255); ++d) within += histogram[std::size_t(d)];
    return double(within) / double(pixels);
}

Comparison compare(const Image& a, const Image& b) {
    requireSameSize(a, b);
    Comparison result;
    result.pixels = std::size_t(a.width) * std::size_t(a.height);
    double squares = 0.0;
    for (std::size_t i = 0; i < result.pixels; ++i) {
        for (std::size_t c = 0; c < 3; ++c) {
            double d = double(a.pixels[i * 4 + c]) - double(b.pixels[i * 4 + c]);
            squares += d * d;
        }
        int d = pixelDiff(a, b, i);
        result.histogram[std::size_t(d)] += 1;
        result.maxDiff = std::max(result.maxDiff, d);
    }
    double mse = result.pixels == 0 ? 0.0 : squares / (3.0 * double(result.pixels));
    result.psnr = mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
    return result;
}

Image diffImage(const Image& a, const Image& b) {
    requireSameSize(a, b);
    Image out(a.width, a.height);
    for (std::size_t i = 0; i < std::size_t(a.width) * std::size_t(a.height); ++i) {
        Rgb c = heat(pixelDiff(a, b, i));
        out.pixels[i * 4 + 0] = std::uint8_t(std::lround(c.r));
        out.pixels[i * 4 + 1] = std::uint8_t(std::lround(c.g));
        out.pixels[i * 4 + 2] = std::uint8_t(std::lround(c.b));
        out.pixels[i * 4 + 3] = 255;
    }
    return out;
}

} // namespace phong
