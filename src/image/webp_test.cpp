// Tests of readWebp: lossless WebPs encoded by libwebp in the test itself decode to exactly
// their texels; truncated, corrupt and oversized files are refused with one line. In a build
// without libwebp, every WebP is refused with the line that says why.

#include "image/png.hpp"
#include "image/texture_formats.hpp"
#include "support/error_expect.hpp"
#include "support/image_expect.hpp"
#include "support/texture_files.hpp"

#include <phong/error.hpp>

#include <gtest/gtest.h>

#include <filesystem>

namespace phong {
namespace {

namespace fs = std::filesystem;
using testing::Bytes;
using testing::errorMessage;

Image noisy(int width, int height) {
    Image image(width, height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = std::uint8_t(i % 4 == 3 ? 1 + i * 7 % 255 : i * 29 + 3); // alpha never 0
    return image;
}

std::string write(const std::string& name, const Bytes& bytes) {
    fs::path path = testing::freshTempDir("webp-" + name) / (name + ".webp");
    testing::writeBytes(path, bytes);
    return path.string();
}

// A RIFF WebP holding one VP8L chunk of `payload`.
Bytes vp8l(const Bytes& payload) {
    auto le32 = [](std::uint32_t v) {
        return Bytes{std::uint8_t(v), std::uint8_t(v >> 8), std::uint8_t(v >> 16), std::uint8_t(v >> 24)};
    };
    Bytes b{'R', 'I', 'F', 'F'};
    Bytes size = le32(std::uint32_t(4 + 8 + payload.size() + payload.size() % 2));
    b.insert(b.end(), size.begin(), size.end());
    b.insert(b.end(), {'W', 'E', 'B', 'P', 'V', 'P', '8', 'L'});
    Bytes chunk = le32(std::uint32_t(payload.size()));
    b.insert(b.end(), chunk.begin(), chunk.end());
    b.insert(b.end(), payload.begin(), payload.end());
    if (payload.size() % 2) b.push_back(0);
    return b;
}

class ReadWebp : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!webpSupported()) GTEST_SKIP() << "built without libwebp (ReadWebpAbsent checks the refusal)";
    }
};

TEST_F(ReadWebp, LosslessDecodesToExactlyItsTexels) {
    for (auto [w, h] : {std::pair{1, 1}, std::pair{7, 5}, std::pair{64, 3}}) {
        Image image = noisy(w, h);
        Image back = readWebp(write("lossless-" + std::to_string(w), testing::webpOf(image)));
        EXPECT_EQ(back.width, w);
        EXPECT_EQ(back.height, h);
        EXPECT_EQ(back.pixels, image.pixels);
    }
}

TEST_F(ReadWebp, TruncatedCorruptAndOversizedFilesAreRefused) {
    Bytes good = testing::webpOf(noisy(16, 16));
    std::string cut = write("cut", Bytes(good.begin(), good.begin() + std::ptrdiff_t(good.size() / 2)));
    EXPECT_EQ(errorMessage([&] { readWebp(cut); }, ExitCode::BadInput), cut + ": truncated WebP data");
    std::string header = write("header-only", Bytes(good.begin(), good.begin() + 16));
    EXPECT_EQ(errorMessage([&] { readWebp(header); }, ExitCode::BadInput), header + ": truncated WebP data");
    std::string garbage = write("garbage", vp8l({0x2f, 0x10, 0x00, 0x00, 0x00, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff}));
    EXPECT_EQ(errorMessage([&] { readWebp(garbage); }, ExitCode::BadInput), garbage + ": invalid WebP bitstream");
    // A VP8L header of 16383×16383 (WebP's largest): over kMaxTexturePixels, refused before decoding.
    std::string huge = write("huge", vp8l({0x2f, 0xfe, 0xbf, 0xff, 0x0f, 0, 0, 0, 0}));
    EXPECT_EQ(errorMessage([&] { readWebp(huge); }, ExitCode::BadInput),
              huge + ": image is 16383x16383 pixels, over the limit of 16384 per side and 67108864 in all");
}

TEST_F(ReadWebp, ReadImageKnowsWebpByItsSignature) {
    Image image = noisy(3, 2);
    fs::path path = testing::freshTempDir("read-image-webp") / "texture.tga"; // a WebP under a TGA's name
    testing::writeBytes(path, testing::webpOf(image));
    EXPECT_EQ(readImage(path.string()).pixels, image.pixels);
}

TEST(ReadWebpAbsent, WithoutLibwebpEveryWebpIsRefusedSayingWhy) {
    if (webpSupported()) GTEST_SKIP() << "built with libwebp";
    std::string path = write("absent", vp8l({0x2f, 0, 0, 0, 0}));
    EXPECT_EQ(errorMessage([&] { readImage(path); }, ExitCode::BadInput),
              path + ": WebP textures need libwebp, which was not found when phong was built "
                     "(scripts/install-deps.sh installs libwebp-dev)");
}

} // namespace
} // namespace phong
