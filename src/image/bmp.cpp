// BMP (Windows bitmap), phong's own strict reader.
//
// Consumes: a BITMAPFILEHEADER, then a BITMAPINFOHEADER (40 bytes), BITMAPV4HEADER (108) or
//           BITMAPV5HEADER (124); pixels 8-bit paletted, 24-bit BGR or 32-bit BGRx (BI_RGB),
//           or 32-bit BI_BITFIELDS (masks after a 40-byte header, inside a V4/V5 one); rows
//           bottom-up (height > 0) or top-down (height < 0), each padded to 4 bytes.
// Produces: an RGBA8 Image, top row first. Alpha comes only from a V4/V5 BI_BITFIELDS alpha
//           mask; BI_RGB's 4th byte is unused (Microsoft's definition), so it is 255.
//
// Refused, each with one line: a file cut short before its last row, sizes over the PNG
// reader's limits, other header sizes, planes ≠ 1, other depths and compressions (RLE, JPEG,
// PNG), masks that are zero, overlapping or not contiguous, a palette over 256 colours, an
// index outside the palette, pixel data that starts inside the headers. bfSize and
// biSizeImage (often wrong in real files) and colour-space fields are not used.

#include "image/byte_reader.hpp"
#include "image/png.hpp"
#include "image/texture_formats.hpp"

#include <array>
#include <bit>
#include <vector>

namespace phong {
namespace {

using image_detail::ByteReader;
using image_detail::le16;
using image_detail::le32;

constexpr std::uint32_t kBiRgb = 0, kBiBitfields = 3;
constexpr std::size_t kFileHeaderBytes = 14;

struct BmpHeader {
    std::uint32_t pixelOffset, headerSize, compression, coloursUsed;
    std::int64_t width, height; // height < 0: top-down
    unsigned planes, bits;
    std::array<std::uint32_t, 4> masks{}; // R, G, B, A (BI_BITFIELDS only)
};

std::string str(std::int64_t n) { return std::to_string(n); }

BmpHeader readHeader(ByteReader& in) {
    std::uint8_t f[kFileHeaderBytes + 4];
    in.read(f, sizeof f, "BMP header");
    if (f[0] != 'B' || f[1] != 'M') in.fail("not a BMP file");
    const std::uint32_t size = le32(f + 14);
    if (size != 40 && size != 108 && size != 124)
        in.fail("unsupported BMP header of " + str(size) +
                " bytes (phong reads BITMAPINFOHEADER (40), V4 (108), V5 (124))");
    std::uint8_t h[124];
    in.read(h + 4, size - 4, "BMP header");
    BmpHeader b{
        le32(f + 10), size,        le32(h + 16), le32(h + 32), std::int32_t(le32(h + 4)), std::int32_t(le32(h + 8)),
        le16(h + 12), le16(h + 14)};
    if (b.compression == kBiBitfields && size > 40) {
        for (int c = 0; c < 4; ++c) b.masks[std::size_t(c)] = le32(h + 40 + 4 * c);
    } else if (b.compression == kBiBitfields) { // after a 40-byte header: R, G, B, no alpha
        std::uint8_t m[12];
        in.read(m, sizeof m, "BMP colour masks");
        for (int c = 0; c < 3; ++c) b.masks[std::size_t(c)] = le32(m + 4 * c);
    }
    return b;
}

void checkMasks(const ByteReader& in, const std::array<std::uint32_t, 4>& masks) {
    std::uint32_t seen = 0;
    for (std::size_t c = 0; c < 4; ++c) {
        const std::uint32_t m = masks[c];
        if (m == 0 && c < 3) in.fail("BMP colour mask " + str(std::int64_t(c)) + " is zero");
        const bool contiguous = m == 0 || std::has_single_bit((std::uint64_t(m) >> std::countr_zero(m)) + 1);
        if (!contiguous || (seen & m)) {
            char hex[9];
            std::snprintf(hex, sizeof hex, "%08x", m);
            in.fail("BMP colour mask 0x" + std::string(hex) + " is not one run of bits apart from the others");
        }
        seen |= m;
    }
}

void checkHeader(const ByteReader& in, const BmpHeader& b) {
    if (b.width < 0) in.fail("BMP width " + str(b.width) + " is negative");
    if (b.planes != 1) in.fail("BMP has " + str(b.planes) + " planes (must be 1)");
    if (b.compression != kBiRgb && b.compression != kBiBitfields)
        in.fail("unsupported BMP compression " + str(b.compression) + " (phong reads BI_RGB (0) and BI_BITFIELDS (3))");
    if (b.compression == kBiRgb && b.bits != 8 && b.bits != 24 && b.bits != 32)
        in.fail("unsupported BMP depth of " + str(b.bits) + " bits (phong reads 8, 24 and 32)");
    if (b.compression == kBiBitfields && b.bits != 32)
        in.fail("unsupported BI_BITFIELDS BMP depth of " + str(b.bits) + " bits (phong reads 32)");
    if (b.compression == kBiBitfields) checkMasks(in, b.masks);
    if (b.bits == 8 && b.coloursUsed > 256) in.fail("BMP palette of " + str(b.coloursUsed) + " colours (at most 256)");
    image_detail::checkImageSize(in.path(), b.width, b.height < 0 ? -b.height : b.height);
}

// A masked field scaled to 0..255, rounded to nearest (an 8-bit mask gives the byte itself).
std::uint8_t field(std::uint32_t pixel, std::uint32_t mask) {
    if (mask == 0) return 255; // no alpha mask: opaque
    const int shift = std::countr_zero(mask);
    const std::uint64_t max = mask >> shift, v = (pixel & mask) >> shift;
    return std::uint8_t((v * 510 + max) / (2 * max));
}

// One row of the file → RGBA8.
struct RowDecoder {
    const BmpHeader& b;
    std::vector<std::array<std::uint8_t, 4>> palette; // RGBA

    void decode(const ByteReader& in, const std::uint8_t* p, std::uint8_t* out, int width) const {
        for (int x = 0; x < width; ++x, out += 4) {
            if (b.bits == 8) {
                if (p[x] >= palette.size())
                    in.fail("BMP palette index " + str(p[x]) + " is outside the palette (entries 0.." +
                            str(std::int64_t(palette.size()) - 1) + ")");
                std::memcpy(out, palette[p[x]].data(), 4);
            } else if (b.bits == 24) {
                const std::uint8_t* q = p + 3 * x;
                out[0] = q[2], out[1] = q[1], out[2] = q[0], out[3] = 255;
            } else if (b.compression == kBiRgb) {
                const std::uint8_t* q = p + 4 * x;
                out[0] = q[2], out[1] = q[1], out[2] = q[0], out[3] = 255;
            } else {
                const std::uint32_t v = le32(p + 4 * x);
                for (std::size_t c = 0; c < 4; ++c) out[c] = field(v, b.masks[c]);
            }
        }
    }
};

// BGRx entries (4 bytes each with these headers); all 256 where biClrUsed is 0.
std::vector<std::array<std::uint8_t, 4>> readPalette(ByteReader& in, const BmpHeader& b) {
    std::vector<std::array<std::uint8_t, 4>> palette;
    if (b.bits != 8) return palette;
    palette.resize(b.coloursUsed == 0 ? 256 : b.coloursUsed);
    std::uint8_t e[4];
    for (auto& rgba : palette) {
        in.read(e, 4, "BMP palette");
        rgba = {e[2], e[1], e[0], 255};
    }
    return palette;
}

} // namespace

Image readBmp(const std::string& path) {
    ByteReader in(path);
    const BmpHeader header = readHeader(in);
    checkHeader(in, header);
    const RowDecoder rows{header, readPalette(in, header)};
    if (header.pixelOffset < in.offset())
        in.fail("BMP pixel data at byte " + str(header.pixelOffset) + " starts inside the headers (they end at byte " +
                str(std::int64_t(in.offset())) + ")");
    in.seek(header.pixelOffset);
    const std::int64_t height = header.height < 0 ? -header.height : header.height;
    const std::size_t stride = (std::size_t(header.width) * header.bits + 31) / 32 * 4;
    in.require(stride * std::uint64_t(height), "BMP pixel data");

    Image image(int(header.width), int(height));
    std::vector<std::uint8_t> row(stride);
    for (int y = 0; y < image.height; ++y) {
        in.read(row.data(), stride, "BMP pixel data");
        rows.decode(in, row.data(), image.at(0, y), image.width);
    }
    if (header.height > 0) image_detail::flipRows(image);
    return image;
}

} // namespace phong
