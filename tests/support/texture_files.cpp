// The byte builders of texture_files.hpp. Written from the formats' definitions (Truevision's
// TGA 2.0 specification, Microsoft's BITMAPINFOHEADER/V4/V5), not from any reader.
#include "support/texture_files.hpp"

#include <cstring>

#if PHONG_HAVE_WEBP
#include <webp/encode.h>
#endif

namespace phong::testing {
namespace {

void put16(Bytes& b, unsigned v) {
    b.push_back(std::uint8_t(v));
    b.push_back(std::uint8_t(v >> 8));
}
void put32(Bytes& b, std::uint32_t v) {
    put16(b, v & 0xffff);
    put16(b, v >> 16);
}
void append(Bytes& b, const Bytes& more) { b.insert(b.end(), more.begin(), more.end()); }

// The image's texels bottom row first, each as BGRA: what both whole-image writers store.
Bytes bgraBottomUp(const Image& image) {
    Bytes out;
    for (int y = image.height - 1; y >= 0; --y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            out.insert(out.end(), {p[2], p[1], p[0], p[3]});
        }
    return out;
}

// TGA packets over 4-byte pixels: runs of 2..128 equal pixels, raw packets of up to 128 between.
Bytes rlePackets(const Bytes& pixels) {
    const std::size_t n = pixels.size() / 4;
    auto same = [&](std::size_t a, std::size_t b) { return std::memcmp(&pixels[a * 4], &pixels[b * 4], 4) == 0; };
    Bytes out;
    for (std::size_t i = 0; i < n;) {
        std::size_t run = 1;
        while (i + run < n && run < 128 && same(i, i + run)) ++run;
        if (run > 1) {
            out.push_back(std::uint8_t(0x80 | (run - 1)));
            out.insert(out.end(), &pixels[i * 4], &pixels[i * 4] + 4);
            i += run;
            continue;
        }
        std::size_t raw = 1;
        while (i + raw < n && raw < 128 && !(i + raw + 1 < n && same(i + raw, i + raw + 1))) ++raw;
        out.push_back(std::uint8_t(raw - 1));
        out.insert(out.end(), &pixels[i * 4], &pixels[(i + raw) * 4]);
        i += raw;
    }
    return out;
}

} // namespace

Bytes tgaBytes(const TgaSpec& s) {
    Bytes b{std::uint8_t(s.id.size()), s.mapType, s.imageType};
    put16(b, s.mapFirst);
    put16(b, s.mapLength);
    b.push_back(s.mapBits);
    put16(b, 0); // x origin
    put16(b, 0); // y origin
    put16(b, s.width);
    put16(b, s.height);
    b.push_back(s.depth);
    b.push_back(s.descriptor);
    append(b, s.id);
    append(b, s.map);
    append(b, s.data);
    return b;
}

Bytes bmpBytes(const BmpSpec& s) {
    const bool masksAfter = s.compression == 3 && s.headerSize == 40;
    const std::uint32_t headers = 14 + s.headerSize + (masksAfter ? 12 : 0) + std::uint32_t(s.palette.size());
    const std::uint32_t offset = s.pixelOffset < 0 ? headers : std::uint32_t(s.pixelOffset);
    Bytes b{'B', 'M'};
    put32(b, offset + std::uint32_t(s.rows.size())); // bfSize
    put32(b, 0);
    put32(b, offset);
    Bytes info;
    put32(info, s.headerSize);
    put32(info, std::uint32_t(s.width));
    put32(info, std::uint32_t(s.height));
    put16(info, s.planes);
    put16(info, s.bits);
    put32(info, s.compression);
    put32(info, std::uint32_t(s.rows.size())); // biSizeImage
    put32(info, 2835);                         // 72 dpi, both ways
    put32(info, 2835);
    put32(info, s.coloursUsed);
    put32(info, 0);
    for (std::uint32_t m : s.masks)
        if (info.size() < s.headerSize) put32(info, m);
    if (s.headerSize > 56 && info.size() < s.headerSize) put32(info, 0x73524742); // 'sRGB' colour space
    info.resize(s.headerSize, 0); // endpoints, gamma, intent, profile: zero
    append(b, info);
    if (masksAfter)
        for (int c = 0; c < 3; ++c) put32(b, s.masks[std::size_t(c)]);
    append(b, s.palette);
    if (b.size() < offset)
        b.resize(offset, 0); // a gap before the pixels (an offset inside the headers is left as damage)
    append(b, s.rows);
    return b;
}

Bytes tgaOf(const Image& image, bool rle) {
    TgaSpec s;
    s.imageType = rle ? 10 : 2;
    s.descriptor = 8; // bottom-up, 8 alpha bits
    s.width = std::uint16_t(image.width);
    s.height = std::uint16_t(image.height);
    s.data = rle ? rlePackets(bgraBottomUp(image)) : bgraBottomUp(image);
    return tgaBytes(s);
}

Bytes bmpOf(const Image& image) {
    BmpSpec s;
    s.width = image.width;
    s.height = image.height;
    s.bits = 32;
    s.compression = 3;
    s.headerSize = 124;
    s.masks = {0x00ff0000, 0x0000ff00, 0x000000ff, 0xff000000};
    s.rows = bgraBottomUp(image); // 4-byte pixels: rows need no padding
    return bmpBytes(s);
}

Bytes webpOf([[maybe_unused]] const Image& image) {
#if PHONG_HAVE_WEBP
    std::uint8_t* out = nullptr;
    const std::size_t size =
        WebPEncodeLosslessRGBA(image.pixels.data(), image.width, image.height, image.width * 4, &out);
    Bytes bytes(out, out + size);
    WebPFree(out);
    return bytes;
#else
    return {};
#endif
}

} // namespace phong::testing
