// The procedural brick map: size, running bond, grey mortar, reddish bricks, seamless tiling.
#include "scene/assets.hpp"

#include <phong/error.hpp>
#include <phong/texture.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace phong {
namespace {

constexpr int kSize = 256; // the layout scales with the size; a smaller one keeps the test quick

const Image& brick() {
    static const Image image = makeBrickImage(kSize);
    return image;
}

bool isMortar(const std::uint8_t* p) {
    // Light grey: bright and nearly unsaturated (bricks are red: R far above G and B).
    return p[0] > 140 && std::abs(p[0] - p[1]) < 24 && std::abs(p[1] - p[2]) < 24;
}

int channelDiff(const std::uint8_t* a, const std::uint8_t* b) {
    return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

// Mean colour difference between column x and column x+1 (wrapping), over every row.
double columnStep(const Image& im, int x) {
    double sum = 0.0;
    for (int y = 0; y < im.height; ++y) sum += channelDiff(im.at(x, y), im.at((x + 1) % im.width, y));
    return sum / im.height;
}
double rowStep(const Image& im, int y) {
    double sum = 0.0;
    for (int x = 0; x < im.width; ++x) sum += channelDiff(im.at(x, y), im.at(x, (y + 1) % im.height));
    return sum / im.width;
}

TEST(Brick, IsASquareOpaqueImageOfTheAskedSize) {
    const Image im = makeBrickImage(64);
    EXPECT_EQ(im.width, 64);
    EXPECT_EQ(im.height, 64);
    ASSERT_EQ(im.pixels.size(), std::size_t(64 * 64 * 4));
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) ASSERT_EQ(im.at(x, y)[3], 255);
}

TEST(Brick, IsTheSameEveryTime) { EXPECT_EQ(makeBrickImage(kSize).pixels, brick().pixels); }

TEST(Brick, HasGreyMortarBetweenReddishBricks) {
    std::size_t mortar = 0;
    double r = 0, g = 0, b = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const std::uint8_t* p = brick().at(x, y);
            mortar += isMortar(p) ? 1 : 0;
            r += p[0], g += p[1], b += p[2];
        }
    const double fraction = double(mortar) / (kSize * kSize);
    EXPECT_GT(fraction, 0.05); // joints are visible...
    EXPECT_LT(fraction, 0.35); // ...but the wall is mostly brick
    EXPECT_GT(r, 1.3 * g);
    EXPECT_GT(r, 1.3 * b);
}

TEST(Brick, IsLaidInRunningBond) {
    // 4 bricks across, 8 courses: odd courses are shifted by half a brick, so the middle of a
    // brick in course 0 is a vertical joint in course 1.
    const int x = kSize / 8, course0 = kSize / 16, course1 = 3 * kSize / 16;
    EXPECT_FALSE(isMortar(brick().at(x, course0)));
    EXPECT_TRUE(isMortar(brick().at(x, course1)));
    EXPECT_TRUE(isMortar(brick().at(0, course0))); // the joint at the edge, split across the wrap
    EXPECT_FALSE(isMortar(brick().at(0, course1)));
}

TEST(Brick, TilesWithoutASeam) {
    // Across the wrap (last column → first, last row → first) the image must change no more
    // than between two neighbouring columns or rows inside it.
    for (bool columns : {true, false}) {
        double inside = 0.0;
        for (int i = 0; i + 1 < kSize; ++i) inside += columns ? columnStep(brick(), i) : rowStep(brick(), i);
        inside /= kSize - 1;
        const double seam = columns ? columnStep(brick(), kSize - 1) : rowStep(brick(), kSize - 1);
        EXPECT_LT(seam, 1.5 * inside) << (columns ? "left/right" : "top/bottom");
    }
    // The joints line up: opposite edges are mortar in the same rows and columns.
    int mismatched = 0;
    for (int i = 0; i < kSize; ++i) {
        mismatched += isMortar(brick().at(0, i)) != isMortar(brick().at(kSize - 1, i)) ? 1 : 0;
        mismatched += isMortar(brick().at(i, 0)) != isMortar(brick().at(i, kSize - 1)) ? 1 : 0;
    }
    EXPECT_LE(mismatched, kSize / 25);
}

// Mean red of the texels x in [x0, x0 + 8) (wrapping) in the middle rows of `course`, clear of joints.
double brickRed(int x0, int course) {
    const int courseHeight = kSize / 8, y0 = course * courseHeight + courseHeight / 4;
    double sum = 0.0;
    for (int y = y0; y < y0 + courseHeight / 2; ++y)
        for (int x = x0; x < x0 + 8; ++x) sum += brick().at((x + kSize) % kSize, y)[0];
    return sum / (8.0 * (courseHeight / 2));
}

TEST(Brick, BrickCutByTheEdgeContinuesAcrossTheWrap) {
    // Odd courses are shifted by half a brick, so one brick is split between the right and left
    // edges. Two patches 16 texels apart on either side of the wrap must differ only as much as
    // the mottling within one brick does, clearly less than two patches either side of a joint.
    const int brickWidth = kSize / 4;
    double seam = 0.0, joints = 0.0;
    for (int course = 1; course < 8; course += 2) {
        seam += std::abs(brickRed(-12, course) - brickRed(4, course));
        for (int joint = brickWidth / 2; joint < kSize; joint += brickWidth)
            joints += std::abs(brickRed(joint - 16, course) - brickRed(joint + 8, course)) / 4.0;
    }
    EXPECT_LT(seam, 0.5 * joints);
}

TEST(Brick, TextureIsBuiltOnceWithItsMipChain) {
    const auto texture = brickTexture();
    EXPECT_EQ(texture.get(), brickTexture().get());
    EXPECT_EQ(texture->width(), 512);
    EXPECT_EQ(texture->levels.size(), std::size_t(10)); // 512 → 1
    EXPECT_EQ(texture->name, "builtin:brick");
    EXPECT_EQ(texture->wrap, Wrap::Repeat);
}

TEST(Brick, TooSmallASizeIsAUsageError) { EXPECT_THROW(makeBrickImage(4), Error); }

} // namespace
} // namespace phong
