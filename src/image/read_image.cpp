// readImage: consumes an image file of any format phong reads; produces the reader's RGBA8
// Image. The reader is chosen by the file's first bytes (PNG, JPEG, BMP, WebP), so that a
// file under the wrong name still reads; TGA has no signature, so it is known by TGA 2.0's
// footer or else by its `.tga` name.

#include "image/png.hpp"
#include "image/reader_support.hpp"
#include "image/texture_formats.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>

namespace phong {
namespace {

constexpr char kTgaFooter[] = "TRUEVISION-XFILE."; // the last 18 bytes, its '\0' included

bool endsWithTgaFooter(std::FILE* file) {
    char tail[sizeof kTgaFooter] = {};
    return fseeko(file, -off_t(sizeof tail), SEEK_END) == 0 && std::fread(tail, 1, sizeof tail, file) == sizeof tail &&
           std::memcmp(tail, kTgaFooter, sizeof tail) == 0;
}

bool namedTga(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".tga";
}

} // namespace

Image readImage(const std::string& path) {
    image_detail::File file = image_detail::openForReading(path);
    std::uint8_t magic[12] = {};
    const std::size_t got = std::fread(magic, 1, sizeof magic, file.get());
    static const std::uint8_t png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (got >= 8 && std::memcmp(magic, png, 8) == 0) return readPng(path);
    if (got >= 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) return readJpeg(path);
    if (got >= 2 && magic[0] == 'B' && magic[1] == 'M') return readBmp(path);
    if (got >= 12 && std::memcmp(magic, "RIFF", 4) == 0 && std::memcmp(magic + 8, "WEBP", 4) == 0)
        return readWebp(path);
    if (namedTga(path) || endsWithTgaFooter(file.get())) return readTga(path);
    throw inputError(path, 0, "not a PNG, JPEG, BMP, WebP or TGA image (a TGA file is known by its .tga name)");
}

} // namespace phong
