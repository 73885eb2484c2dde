// TGA (Truevision TARGA), phong's own strict reader.
//
// Consumes: image types 1/9 (colour-mapped: 8-bit indices into a 24- or 32-bit colour map),
//           2/10 (true colour: 24-bit BGR, 32-bit BGRA) and 3/11 (grey: 8 bits); 9, 10 and
//           11 are the run-length-encoded forms. Rows bottom-up (the default) or top-down
//           (descriptor bit 5), left-to-right or right-to-left (bit 4).
// Produces: an RGBA8 Image, top row first. Alpha is the file's 4th byte where the descriptor
//           says 8 alpha bits, else 255.
//
// Refused, each with one line: a file cut short anywhere before its last pixel, sizes over the
// PNG reader's limits, unknown image or colour-map types, depths other than the above, an RLE
// packet that runs past the last pixel, an index outside the colour map, interleaved rows.
// What follows the pixels (TGA 2.0's extension area and footer) is not read.

#include "image/byte_reader.hpp"
#include "image/png.hpp"
#include "image/texture_formats.hpp"

#include <array>
#include <vector>

namespace phong {
namespace {

using image_detail::ByteReader;
using image_detail::le16;

enum class Kind { ColourMapped = 1, TrueColour = 2, Grey = 3 };

struct TgaHeader {
    unsigned idLength, mapType, imageType, mapFirst, mapLength, mapBits, width, height, depth, descriptor;
    Kind kind() const { return Kind(imageType & 7); }
    bool rle() const { return imageType & 8; }
    unsigned alphaBits() const { return descriptor & 0x0f; }
};

TgaHeader readHeader(ByteReader& in) {
    std::uint8_t h[18];
    in.read(h, sizeof h, "TGA header");
    return {h[0], h[1], h[2], le16(h + 3), le16(h + 5), h[7], le16(h + 12), le16(h + 14), h[16], h[17]};
}

std::string str(unsigned n) { return std::to_string(n); }

// Everything the header promises that phong does not read is refused here, before any
// allocation: the rest of the reader may rely on it.
void checkHeader(const ByteReader& in, const TgaHeader& t) {
    const unsigned type = t.imageType & ~8u;
    if (t.imageType == 0) in.fail("TGA image type 0 holds no image data");
    if (type < 1 || type > 3 || t.imageType > 11)
        in.fail("unknown TGA image type " + str(t.imageType) + " (phong reads 1, 2, 3 and their RLE forms 9, 10, 11)");
    if (t.mapType > 1) in.fail("unknown TGA colour map type " + str(t.mapType) + " (0 or 1)");
    if (t.descriptor & 0xc0) in.fail("interleaved TGA rows (image descriptor bits 6-7) are not supported");
    switch (t.kind()) {
    case Kind::ColourMapped:
        if (t.depth != 8) in.fail("unsupported colour-mapped TGA depth of " + str(t.depth) + " bits (phong reads 8)");
        if (t.mapType != 1 || t.mapLength == 0) in.fail("colour-mapped TGA without a colour map");
        if (t.mapBits != 24 && t.mapBits != 32)
            in.fail("unsupported TGA colour map entry of " + str(t.mapBits) + " bits (phong reads 24 and 32)");
        if (t.alphaBits() != 0 && !(t.alphaBits() == 8 && t.mapBits == 32))
            in.fail("TGA descriptor's " + str(t.alphaBits()) + " alpha bits do not fit " + str(t.mapBits) +
                    "-bit colour map entries");
        break;
    case Kind::TrueColour:
        if (t.depth != 24 && t.depth != 32)
            in.fail("unsupported true-colour TGA depth of " + str(t.depth) + " bits (phong reads 24 and 32)");
        if (t.alphaBits() != 0 && !(t.alphaBits() == 8 && t.depth == 32))
            in.fail("TGA descriptor's " + str(t.alphaBits()) + " alpha bits do not fit a " + str(t.depth) +
                    "-bit pixel");
        break;
    case Kind::Grey:
        if (t.depth != 8) in.fail("unsupported grey TGA depth of " + str(t.depth) + " bits (phong reads 8)");
        if (t.alphaBits() != 0)
            in.fail("TGA descriptor's " + str(t.alphaBits()) + " alpha bits do not fit grey pixels");
        break;
    }
    image_detail::checkImageSize(in.path(), t.width, t.height);
}

// How one pixel of the file becomes RGBA8.
struct PixelFormat {
    Kind kind;
    unsigned bytes;
    bool alpha;
    unsigned mapFirst = 0;
    std::vector<std::array<std::uint8_t, 4>> map; // RGBA, entry mapFirst first

    void toRgba(const ByteReader& in, const std::uint8_t* p, std::uint8_t* out) const {
        switch (kind) {
        case Kind::Grey:
            out[0] = out[1] = out[2] = p[0], out[3] = 255;
            return;
        case Kind::TrueColour:
            out[0] = p[2], out[1] = p[1], out[2] = p[0], out[3] = alpha ? p[3] : 255;
            return;
        case Kind::ColourMapped:
            if (p[0] < mapFirst || p[0] - mapFirst >= map.size())
                in.fail("TGA colour index " + str(p[0]) + " is outside the colour map (entries " + str(mapFirst) +
                        ".." + str(mapFirst + unsigned(map.size()) - 1) + ")");
            std::memcpy(out, map[p[0] - mapFirst].data(), 4);
            return;
        }
    }
};

// The colour map, read as the file holds it (BGR or BGRA entries); skipped when the image is
// not colour-mapped (TGA allows a map beside true-colour pixels).
PixelFormat readFormat(ByteReader& in, const TgaHeader& t) {
    PixelFormat f{t.kind(), t.depth / 8, t.alphaBits() == 8};
    const unsigned entryBytes = (t.mapBits + 7) / 8;
    if (t.mapType == 1 && t.kind() != Kind::ColourMapped) {
        in.seek(in.offset() + std::uint64_t(t.mapLength) * entryBytes);
        return f;
    }
    if (t.kind() != Kind::ColourMapped) return f;
    f.mapFirst = t.mapFirst;
    f.map.resize(t.mapLength);
    std::uint8_t e[4];
    for (auto& rgba : f.map) {
        in.read(e, entryBytes, "TGA colour map");
        rgba = {e[2], e[1], e[0], std::uint8_t(f.alpha ? e[3] : 255)};
    }
    return f;
}

void readRaw(ByteReader& in, const PixelFormat& f, Image& image) {
    std::vector<std::uint8_t> row(std::size_t(image.width) * f.bytes);
    for (int y = 0; y < image.height; ++y) {
        in.read(row.data(), row.size(), "TGA pixel data");
        for (int x = 0; x < image.width; ++x) f.toRgba(in, &row[std::size_t(x) * f.bytes], image.at(x, y));
    }
}

// Packets: a header byte (bit 7: run or raw; bits 0-6: count − 1), then one pixel repeated or
// `count` pixels. A packet may cross rows (writers do that, readers accept it) but never the
// end of the image.
void readRle(ByteReader& in, const PixelFormat& f, Image& image) {
    const std::size_t total = std::size_t(image.width) * std::size_t(image.height);
    std::uint8_t* out = image.pixels.data();
    std::uint8_t pixel[4];
    for (std::size_t done = 0; done < total;) {
        const std::uint8_t header = in.byte("TGA RLE data");
        const std::size_t count = (header & 0x7fu) + 1;
        if (count > total - done)
            in.fail("TGA RLE packet at pixel " + std::to_string(done) + " overruns the " + str(unsigned(image.width)) +
                    "x" + str(unsigned(image.height)) + " image (it covers pixels " + std::to_string(done) + ".." +
                    std::to_string(done + count - 1) + " of 0.." + std::to_string(total - 1) + ")");
        if (header & 0x80) {
            in.read(pixel, f.bytes, "TGA RLE data");
            f.toRgba(in, pixel, out);
            for (std::size_t i = 1; i < count; ++i) std::memcpy(out + i * 4, out, 4);
        } else {
            for (std::size_t i = 0; i < count; ++i) {
                in.read(pixel, f.bytes, "TGA RLE data");
                f.toRgba(in, pixel, out + i * 4);
            }
        }
        out += count * 4, done += count;
    }
}

void mirrorRows(Image& image) {
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width / 2; ++x)
            std::swap_ranges(image.at(x, y), image.at(x, y) + 4, image.at(image.width - 1 - x, y));
}

} // namespace

Image readTga(const std::string& path) {
    ByteReader in(path);
    const TgaHeader header = readHeader(in);
    checkHeader(in, header);
    std::uint8_t id[255]; // the image ID: free text, not used
    in.read(id, header.idLength, "TGA image ID");
    const PixelFormat format = readFormat(in, header);
    // Raw pixels take their full size; each RLE packet covers at most 128 pixels for 1 + one pixel's bytes.
    const std::uint64_t pixels = std::uint64_t(header.width) * header.height;
    in.require(header.rle() ? (pixels + 127) / 128 * (1 + format.bytes) : pixels * format.bytes,
               header.rle() ? "TGA RLE data" : "TGA pixel data");
    Image image(int(header.width), int(header.height));
    if (header.rle())
        readRle(in, format, image);
    else
        readRaw(in, format, image);
    if (!(header.descriptor & 0x20)) image_detail::flipRows(image);
    if (header.descriptor & 0x10) mirrorRows(image);
    return image;
}

} // namespace phong
