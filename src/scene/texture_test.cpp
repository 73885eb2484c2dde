// The mip chain: Mesa's glGenerateMipmap filter, checked against values worked out by hand.
#include <phong/error.hpp>
#include <phong/texture.hpp>

#include <gtest/gtest.h>

#include <initializer_list>
#include <vector>

namespace phong {
namespace {

// A w×h image whose red channel is `red` (row-major, top row first), green 0, blue 7, alpha
// `alpha` (or 255).
Image makeImage(int w, int h, std::vector<int> red, std::vector<int> alpha = {}) {
    Image im(w, h);
    for (int i = 0; i < w * h; ++i) {
        im.pixels[std::size_t(i) * 4 + 0] = std::uint8_t(red[std::size_t(i)]);
        im.pixels[std::size_t(i) * 4 + 2] = 7;
        im.pixels[std::size_t(i) * 4 + 3] = std::uint8_t(alpha.empty() ? 255 : alpha[std::size_t(i)]);
    }
    return im;
}

std::vector<int> channel(const Image& im, int c) {
    std::vector<int> out;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) out.push_back(im.at(x, y)[c]);
    return out;
}

// lerp(a, b, w) = a + (((b − a)·w + 128) >> 8), the >> flooring. For even sizes w = 128.
TEST(MipChain, EvenLevelIsTheBoxFilterRoundedLikeLlvmpipe) {
    const Texture t = Texture::fromImage(makeImage(4, 4,
                                                   {10, 20, 200, 100, //
                                                    30, 41, 0, 255,   //
                                                    1, 2, 3, 4,       //
                                                    255, 255, 255, 0}),
                                         "test");
    ASSERT_EQ(t.levels.size(), std::size_t(3));
    EXPECT_EQ(t.levels[1].width, 2);
    EXPECT_EQ(t.levels[1].height, 2);
    // Top left: across 10,20 → 15; 30,41 → 30 + (1536 >> 8) = 36; down 15,36 → 15 + (2816 >> 8) = 26
    //   (the box average 25.25 would round to 25).
    // Top right: 200,100 → 200 + (−12672 >> 8) = 200 − 50 = 150; 0,255 → 0 + (32768 >> 8) = 128;
    //   down 150,128 → 150 + (−2688 >> 8) = 150 − 11 = 139.
    // Bottom left: 1,2 → 1 + (256 >> 8) = 2; 255,255 → 255; down 2,255 → 2 + (32512 >> 8) = 129.
    // Bottom right: 3,4 → 4; 255,0 → 255 + (−32512 >> 8) = 255 − 127 = 128; down 4,128 → 4 + 62 = 66.
    EXPECT_EQ(channel(t.levels[1], 0), (std::vector<int>{26, 139, 129, 66}));
    // Level 2 from 26 139 / 129 66: across 26 + (14592 >> 8) = 83; 129 + (−7936 >> 8) = 98;
    //   down 83 + (2048 >> 8) = 91.
    EXPECT_EQ(t.levels[2].width, 1);
    EXPECT_EQ(t.levels[2].height, 1);
    EXPECT_EQ(channel(t.levels[2], 0), (std::vector<int>{91}));
    EXPECT_EQ(channel(t.levels[2], 2), (std::vector<int>{7})); // a constant channel stays constant
}

TEST(MipChain, OddThreeByThreeSamplesTheCentreTexelNotTheAverage) {
    // 3 → 1: x = (0 + ½)·3/1 − ½ = 1 exactly, weight 0: the centre texel alone.
    const Texture t = Texture::fromImage(makeImage(3, 3, {0, 0, 0, 0, 90, 0, 0, 0, 0}));
    ASSERT_EQ(t.levels.size(), std::size_t(2));
    EXPECT_EQ(channel(t.levels[1], 0), (std::vector<int>{90})); // a box filter would give 10
}

TEST(MipChain, OddFiveByThreeUsesQuarterWeights) {
    // 5 → 2: x = (i + ½)·5/2 − ½ = 0.75 (texels 0,1, w 192) and 3.25 (texels 3,4, w 64);
    // 3 → 1: y = 1, w 0, so row 1 alone.
    const Texture t = Texture::fromImage(makeImage(5, 3,
                                                   {9, 9, 9, 9, 9,       //
                                                    0, 100, 50, 200, 80, //
                                                    9, 9, 9, 9, 9}));
    ASSERT_EQ(t.levels.size(), std::size_t(3));
    EXPECT_EQ(t.levels[1].width, 2);
    EXPECT_EQ(t.levels[1].height, 1);
    // 0 + (19328 >> 8) = 75; 200 + (−7552 >> 8) = 200 − 30 = 170.
    EXPECT_EQ(channel(t.levels[1], 0), (std::vector<int>{75, 170}));
    // 2 → 1: w 128: 75 + (12288 >> 8) = 123.
    EXPECT_EQ(channel(t.levels[2], 0), (std::vector<int>{123}));
}

TEST(MipChain, AlphaIsFilteredLikeColour) {
    const Texture t = Texture::fromImage(makeImage(2, 2, {0, 0, 0, 0}, {255, 0, 100, 50}));
    // across 255,0 → 255 + (−32512 >> 8) = 128; 100,50 → 100 + (−6272 >> 8) = 75; down → 128 + (−6656 >> 8) = 102.
    EXPECT_EQ(channel(t.levels[1], 3), (std::vector<int>{102}));
}

TEST(MipChain, HalvesEachAxisDownToOneByOne) {
    Image wide(512, 256);
    const Texture t = Texture::fromImage(wide);
    ASSERT_EQ(t.levels.size(), std::size_t(10));
    EXPECT_EQ(t.levels[8].width, 2);
    EXPECT_EQ(t.levels[8].height, 1);
    EXPECT_EQ(t.levels[9].width, 1);
    EXPECT_EQ(t.levels[9].height, 1);

    const Texture odd = Texture::fromImage(Image(5, 3));
    ASSERT_EQ(odd.levels.size(), std::size_t(3));
    EXPECT_EQ(odd.levels[1].width, 2);
    EXPECT_EQ(odd.levels[1].height, 1);
    EXPECT_EQ(odd.levels[2].width, 1);
}

TEST(MipChain, KeepsTheBaseAndNameAndDefaultsToTrilinearRepeat) {
    const Image base = makeImage(2, 1, {1, 2});
    const Texture t = Texture::fromImage(base, "wall.png");
    EXPECT_EQ(t.levels[0].pixels, base.pixels);
    EXPECT_EQ(t.name, "wall.png");
    EXPECT_EQ(t.wrap, Wrap::Repeat);
    EXPECT_EQ(t.filter, Filter::Trilinear);
}

TEST(MipChain, EmptyImageIsAnInputError) {
    try {
        (void)Texture::fromImage(Image{}, "empty.png");
        ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::BadInput);
    }
}

TEST(WhiteTexture, IsOneSharedOpaqueWhiteTexel) {
    const auto white = whiteTexture();
    EXPECT_EQ(white.get(), whiteTexture().get());
    ASSERT_EQ(white->levels.size(), std::size_t(1));
    EXPECT_EQ(white->levels[0].pixels, (std::vector<std::uint8_t>{255, 255, 255, 255}));
}

} // namespace
} // namespace phong
