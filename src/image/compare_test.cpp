// Tests of compare() and diffImage(): exact PSNR for a known MSE, the difference histogram,
// fractionWithin, and the heat colours.

#include "image/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace phong {
namespace {

Image filled(int width, int height, std::uint8_t value) {
    Image image(width, height);
    for (auto& byte : image.pixels) byte = value;
    return image;
}

void setRgb(Image& image, int x, int y, int r, int g, int b) {
    image.at(x, y)[0] = std::uint8_t(r);
    image.at(x, y)[1] = std::uint8_t(g);
    image.at(x, y)[2] = std::uint8_t(b);
}

TEST(Compare, IdenticalImagesHaveInfinitePsnrAndEmptyDifferences) {
    Comparison c = compare(filled(5, 3, 77), filled(5, 3, 77));
    EXPECT_TRUE(std::isinf(c.psnr));
    EXPECT_GT(c.psnr, 0.0);
    EXPECT_EQ(c.maxDiff, 0);
    EXPECT_EQ(c.pixels, 15u);
    EXPECT_EQ(c.histogram[0], 15u);
    EXPECT_DOUBLE_EQ(c.fractionWithin(0), 1.0);
}

// Two pixels, six RGB channels; one channel off by 3: MSE = 9 / 6 = 1.5.
TEST(Compare, PsnrIsTenLog10Of255SquaredOverMse) {
    Image a = filled(2, 1, 100);
    Image b = a;
    setRgb(b, 1, 0, 100, 103, 100);
    EXPECT_DOUBLE_EQ(compare(a, b).psnr, 10.0 * std::log10(255.0 * 255.0 / 1.5));
    // Every channel of every pixel off by 255: MSE = 255², PSNR = 0 dB.
    EXPECT_DOUBLE_EQ(compare(filled(3, 3, 0), filled(3, 3, 255)).psnr, 0.0);
}

TEST(Compare, AlphaIsNotCompared) {
    Image a = filled(2, 2, 10);
    Image b = a;
    b.at(1, 1)[3] = 200;
    Comparison c = compare(a, b);
    EXPECT_TRUE(std::isinf(c.psnr));
    EXPECT_EQ(c.maxDiff, 0);
}

// Pixels with largest channel differences 0, 1, 1 (in two channels) and 5.
TEST(Compare, HistogramCountsPixelsByTheirLargestChannelDifference) {
    Image a = filled(4, 1, 50);
    Image b = a;
    setRgb(b, 1, 0, 51, 50, 50);
    setRgb(b, 2, 0, 49, 51, 50);
    setRgb(b, 3, 0, 50, 52, 45);
    Comparison c = compare(a, b);
    EXPECT_EQ(c.maxDiff, 5);
    EXPECT_EQ(c.histogram[0], 1u);
    EXPECT_EQ(c.histogram[1], 2u);
    EXPECT_EQ(c.histogram[2], 0u);
    EXPECT_EQ(c.histogram[5], 1u);
    EXPECT_DOUBLE_EQ(c.fractionWithin(-1), 0.0);
    EXPECT_DOUBLE_EQ(c.fractionWithin(0), 0.25);
    EXPECT_DOUBLE_EQ(c.fractionWithin(1), 0.75);
    EXPECT_DOUBLE_EQ(c.fractionWithin(4), 0.75);
    EXPECT_DOUBLE_EQ(c.fractionWithin(5), 1.0);
    EXPECT_DOUBLE_EQ(c.fractionWithin(1000), 1.0);
    // MSE = (1 + 1 + 1 + 4 + 25) / 12
    EXPECT_DOUBLE_EQ(c.psnr, 10.0 * std::log10(255.0 * 255.0 / (32.0 / 12.0)));
}

TEST(Compare, DifferentSizesAreRefused) {
    EXPECT_THROW(compare(filled(2, 2, 0), filled(2, 3, 0)), std::invalid_argument);
    EXPECT_THROW(diffImage(filled(2, 2, 0), filled(3, 2, 0)), std::invalid_argument);
}

// 0 → black, 1 LSB → already plainly blue, 31 → red, 255 → yellow; always opaque.
TEST(DiffImage, MapsTheLargestChannelDifferenceToAHeatColour) {
    Image a = filled(4, 1, 0);
    Image b = a;
    setRgb(b, 1, 0, 0, 1, 0);
    setRgb(b, 2, 0, 31, 0, 0);
    setRgb(b, 3, 0, 0, 0, 255);
    Image d = diffImage(a, b);
    ASSERT_EQ(d.width, 4);
    ASSERT_EQ(d.height, 1);
    const std::vector<std::uint8_t> expected{0, 0, 0, 255, 0, 0, 200, 255, 255, 0, 0, 255, 255, 255, 0, 255};
    EXPECT_EQ(d.pixels, expected);
}

} // namespace
} // namespace phong
