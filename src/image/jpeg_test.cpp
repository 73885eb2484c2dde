// Tests of readJpeg: JPEGs encoded by libjpeg in the test itself (RGB, grey, Adobe CMYK,
// progressive), decoded within JPEG's tolerance; truncated, garbage and oversize files fail.

#include "image/png.hpp"
#include "support/error_expect.hpp"
#include "support/image_expect.hpp"
#include "support/test_files.hpp"

#include <phong/error.hpp>

#include <gtest/gtest.h>
#include <jpeglib.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace phong {
namespace {

namespace fs = std::filesystem;
using testing::Bytes;
using testing::errorMessage;
using testing::readBytes;
using testing::writeBytes;

// Quality 100, no chroma subsampling: a block of one colour comes back within a few LSB.
constexpr int kTolerance = 3;

struct JpegSpec {
    int width = 16;
    int height = 16;
    int components = 3;
    J_COLOR_SPACE colourSpace = JCS_RGB;
    bool progressive = false;
    Bytes samples; // width·height·components, top row first
};

void encode(const JpegSpec& spec, const fs::path& path) {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    ASSERT_NE(file, nullptr);
    jpeg_compress_struct cinfo{};
    jpeg_error_mgr errors{};
    cinfo.err = jpeg_std_error(&errors); // the test's own encoder: its errors may exit
    jpeg_create_compress(&cinfo);
    jpeg_stdio_dest(&cinfo, file);
    cinfo.image_width = JDIMENSION(spec.width);
    cinfo.image_height = JDIMENSION(spec.height);
    cinfo.input_components = spec.components;
    cinfo.in_color_space = spec.colourSpace;
    jpeg_set_defaults(&cinfo);
    jpeg_set_quality(&cinfo, 100, TRUE);
    for (int c = 0; c < cinfo.num_components; ++c)
        cinfo.comp_info[c].h_samp_factor = cinfo.comp_info[c].v_samp_factor = 1;
    if (spec.progressive) jpeg_simple_progression(&cinfo);
    jpeg_start_compress(&cinfo, TRUE);
    while (cinfo.next_scanline < cinfo.image_height) {
        JSAMPROW row = const_cast<JSAMPROW>(
            &spec.samples[std::size_t(cinfo.next_scanline) * std::size_t(spec.width) * std::size_t(spec.components)]);
        jpeg_write_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_compress(&cinfo);
    jpeg_destroy_compress(&cinfo);
    std::fclose(file);
}

// Four 8×8 blocks (JPEG's block size, so that no block mixes colours), one colour each.
JpegSpec quadrants(int components, J_COLOR_SPACE space, const std::vector<Bytes>& colours) {
    JpegSpec spec{16, 16, components, space};
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const Bytes& c = colours[std::size_t((y / 8) * 2 + x / 8)];
            spec.samples.insert(spec.samples.end(), c.begin(), c.end());
        }
    return spec;
}

void expectQuadrants(const Image& image, const std::vector<Bytes>& rgb) {
    ASSERT_EQ(image.width, 16);
    ASSERT_EQ(image.height, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const Bytes& want = rgb[std::size_t((y / 8) * 2 + x / 8)];
            const std::uint8_t* got = image.at(x, y);
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(int(got[c]), int(want[std::size_t(c)]), kTolerance)
                    << "pixel " << x << "," << y << " channel " << c;
            ASSERT_EQ(got[3], 255);
        }
}

const std::vector<Bytes> kRgbQuadrants{{200, 30, 40}, {20, 180, 60}, {30, 40, 220}, {128, 128, 128}};

TEST(ReadJpeg, RgbDecodesWithinJpegTolerance) {
    fs::path path = testing::freshTempDir("jpeg-rgb") / "rgb.jpg";
    encode(quadrants(3, JCS_RGB, kRgbQuadrants), path);
    expectQuadrants(readJpeg(path.string()), kRgbQuadrants);
}

TEST(ReadJpeg, ProgressiveDecodesLikeBaseline) {
    fs::path path = testing::freshTempDir("jpeg-progressive") / "progressive.jpg";
    JpegSpec spec = quadrants(3, JCS_RGB, kRgbQuadrants);
    spec.progressive = true;
    encode(spec, path);
    expectQuadrants(readJpeg(path.string()), kRgbQuadrants);
}

TEST(ReadJpeg, GreyBecomesEqualRgb) {
    fs::path path = testing::freshTempDir("jpeg-grey") / "grey.jpg";
    encode(quadrants(1, JCS_GRAYSCALE, {{0}, {60}, {200}, {255}}), path);
    Image image = readJpeg(path.string());
    expectQuadrants(image, {{0, 0, 0}, {60, 60, 60}, {200, 200, 200}, {255, 255, 255}});
    EXPECT_EQ(image.at(12, 3)[0], image.at(12, 3)[2]);
}

// libjpeg marks CMYK it writes with Adobe's APP14, whose convention is inverted inks
// (255 = no ink): C=255 M=0 Y=0 K=255 is full magenta and yellow ink on white = red.
TEST(ReadJpeg, AdobeCmykIsConvertedToRgb) {
    fs::path path = testing::freshTempDir("jpeg-cmyk") / "cmyk.jpg";
    encode(quadrants(4, JCS_CMYK, {{255, 0, 0, 255}, {0, 255, 0, 255}, {255, 255, 255, 0}, {255, 255, 255, 255}}),
           path);
    expectQuadrants(readJpeg(path.string()), {{255, 0, 0}, {0, 255, 0}, {0, 0, 0}, {255, 255, 255}});
}

TEST(ReadJpeg, TruncatedFileIsAnInputError) {
    fs::path dir = testing::freshTempDir("jpeg-truncated");
    encode(quadrants(3, JCS_RGB, kRgbQuadrants), dir / "good.jpg");
    Bytes bytes = readBytes(dir / "good.jpg");
    fs::path truncated = dir / "truncated.jpg";
    writeBytes(truncated, Bytes(bytes.begin(), bytes.begin() + std::ptrdiff_t(bytes.size() * 3 / 4)));
    EXPECT_EQ(errorMessage([&] { readJpeg(truncated.string()); }, ExitCode::BadInput),
              truncated.string() + ": invalid JPEG: Premature end of JPEG file");
}

TEST(ReadJpeg, GarbageAfterTheMagicIsAnInputError) {
    fs::path garbage = testing::freshTempDir("jpeg-garbage") / "garbage.jpg";
    writeBytes(garbage, Bytes{0xFF, 0xD8, 0xFF, 0x00, 'j', 'u', 'n', 'k', 0x13, 0x37});
    std::string message = errorMessage([&] { readImage(garbage.string()); }, ExitCode::BadInput);
    EXPECT_EQ(message.rfind(garbage.string() + ": invalid JPEG: ", 0), 0u) << message;
}

TEST(ReadJpeg, OversizeHeaderIsRejectedBeforeDecoding) {
    fs::path dir = testing::freshTempDir("jpeg-oversize");
    encode(quadrants(3, JCS_RGB, kRgbQuadrants), dir / "good.jpg");
    Bytes bytes = readBytes(dir / "good.jpg");
    // SOF0: FF C0, length (2), precision (1), height (2), width (2). Claim 20000×20000.
    std::size_t sof = 0;
    while (sof + 1 < bytes.size() && !(bytes[sof] == 0xFF && bytes[sof + 1] == 0xC0)) ++sof;
    ASSERT_LT(sof + 9, bytes.size());
    for (std::size_t at : {sof + 5, sof + 7}) {
        bytes[at] = 20000 >> 8;
        bytes[at + 1] = 20000 & 0xFF;
    }
    fs::path huge = dir / "huge.jpg";
    writeBytes(huge, bytes);
    EXPECT_EQ(errorMessage([&] { readJpeg(huge.string()); }, ExitCode::BadInput),
              huge.string() + ": image is 20000x20000 pixels, over the limit of 16384 per side and 67108864 in all");
}

TEST(ReadJpeg, MissingFileIsAnInputError) {
    std::string missing = (testing::freshTempDir("jpeg-missing") / "nope.jpg").string();
    EXPECT_EQ(errorMessage([&] { readJpeg(missing); }, ExitCode::BadInput),
              missing + ": cannot open: No such file or directory");
}

TEST(ReadImage, PicksTheJpegReaderFromTheSignature) {
    fs::path path = testing::freshTempDir("read-image-jpeg") / "really-a-jpeg.png";
    encode(quadrants(3, JCS_RGB, kRgbQuadrants), path);
    expectQuadrants(readImage(path.string()), kRgbQuadrants);
}

} // namespace
} // namespace phong
