// PNG through libpng.
//
// Consumes: a PNG of any colour type and bit depth (grey, grey+alpha, palette with or without
//           tRNS, RGB, RGBA; 1 to 16 bits; interlaced or not) / an RGBA8 Image to write.
// Produces: an RGBA8 Image, top row first / a PNG that replaces its target in one rename.
//
// libpng reports errors by longjmp. Every setjmp below sits in a small function whose
// automatic objects are all trivially destructible, so a jump skips no destructor (the rule
// of [csetjmp]); buffers are allocated by the callers, outside those functions.

#include "image/png.hpp"

#include "image/reader_support.hpp"

#include <phong/error.hpp>

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <new>
#include <random>
#include <sstream>
#include <unistd.h>
#include <vector>
#include <zlib.h>

namespace phong {
namespace {

using image_detail::File;

constexpr std::size_t kSignatureBytes = 8;

// Where libpng's error callback leaves its words for the code after setjmp.
struct PngFailure {
    char message[256] = {};
};

[[noreturn]] void onPngError(png_structp png, png_const_charp message) {
    auto* failure = static_cast<PngFailure*>(png_get_error_ptr(png));
    std::snprintf(failure->message, sizeof failure->message, "%s", message);
    png_longjmp(png, 1);
}

// Warnings are about damage libpng has already recovered from (a bad CRC in an ancillary
// chunk); they are not the user's concern and must not clutter stderr.
void onPngWarning(png_structp, png_const_charp) {}

// Our own stdio callbacks, so that a short read says "unexpected end of file" instead of
// libpng's "Read Error", and every write is checked.
void readFromFile(png_structp png, png_bytep data, std::size_t length) {
    auto* file = static_cast<std::FILE*>(png_get_io_ptr(png));
    if (std::fread(data, 1, length, file) == length) return;
    png_error(png, std::ferror(file) ? std::strerror(errno) : "unexpected end of file");
}

void writeToFile(png_structp png, png_bytep data, std::size_t length) {
    auto* file = static_cast<std::FILE*>(png_get_io_ptr(png));
    if (std::fwrite(data, 1, length, file) != length) png_error(png, std::strerror(errno));
}

void flushFile(png_structp png) {
    if (std::fflush(static_cast<std::FILE*>(png_get_io_ptr(png))) != 0) png_error(png, std::strerror(errno));
}

// [SECTION] Reading

struct PngReadStruct {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngReadStruct() { png_destroy_read_struct(&png, &info, nullptr); }
};

bool readInfo(png_structp png, png_infop info) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_info(png, info);
    return true;
}

// Sets up the transforms to RGBA8 and decodes into `rows` (height pointers to width·4 bytes).
bool decodeRows(png_structp png, png_infop info, png_bytepp rows, png_uint_32 width) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_expand(png);                            // palette → RGB, grey of 1/2/4 bits → 8 bits, tRNS → alpha
    png_set_strip_16(png);                          // 16 bits → the high byte (no rounding)
    png_set_gray_to_rgb(png);                       // grey → RGB
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER); // opaque alpha where the file has none
    png_set_interlace_handling(png);                // Adam7 → plain rows
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != std::size_t(width) * 4) png_error(png, "cannot convert to RGBA8");
    png_read_image(png, rows);
    png_read_end(png, nullptr); // the rest of the file, IEND included: a truncated file is an error
    return true;
}

std::vector<png_bytep> rowPointers(std::uint8_t* pixels, int width, int height) {
    std::vector<png_bytep> rows(static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) rows[std::size_t(y)] = pixels + std::size_t(y) * std::size_t(width) * 4;
    return rows;
}

// [SECTION] Writing

// The compression every 8-bit PNG phong writes uses (the pixels are the same whatever it is): the
// SUB filter on every row and zlib's run-length strategy. On rendered images (flat
// backgrounds, smooth shading) that is 3-5x faster to encode than libpng's default (level 6,
// the best of five filters per row) for files 5-10 % larger: a batch of small images spends
// most of its time here otherwise (docs/design-notes.md, "Batch rendering").
void setFastCompression(png_structp png) {
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_set_compression_strategy(png, Z_RLE);
}

bool encode(png_structp png, png_infop info, png_bytepp rows, const Image& image) {
    if (setjmp(png_jmpbuf(png))) return false;
    setFastCompression(png);
    png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGB_ALPHA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    return true;
}

// Writes the whole PNG to `file` and closes it; returns "" or why it failed.
std::string writeAndClose(const Image& image, std::FILE* file) {
    PngFailure failure;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &failure, onPngError, onPngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    std::string reason;
    if (!info) {
        reason = "out of memory";
    } else {
        // libpng only reads through the row pointers when it writes; the cast drops const for its C API.
        std::vector<png_bytep> rows =
            rowPointers(const_cast<std::uint8_t*>(image.pixels.data()), image.width, image.height);
        png_set_write_fn(png, file, writeToFile, flushFile);
        if (!encode(png, info, rows.data(), image)) reason = failure.message;
    }
    png_destroy_write_struct(&png, &info);
    // The data must be on the disk before the rename makes it the target (else a crash could
    // leave an empty file under the target's name).
    if (reason.empty() && std::fflush(file) != 0) reason = std::strerror(errno);
    if (reason.empty() && fsync(fileno(file)) != 0) reason = std::strerror(errno);
    if (std::fclose(file) != 0 && reason.empty()) reason = std::strerror(errno);
    return reason;
}

void appendToBytes(png_structp png, png_bytep data, std::size_t length) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
    bool grown = true;
    try {
        out->insert(out->end(), data, data + length);
    } catch (const std::bad_alloc&) { // no C++ exception may cross libpng's C frames
        grown = false;
    }
    if (!grown) png_error(png, "out of memory");
}

void noFlush(png_structp) {}

// `<target>.tmp.<pid>.<random>`: in the target's folder so that rename() cannot cross file systems.
std::string temporaryPathFor(const std::string& path) {
    std::ostringstream name;
    name << path << ".tmp." << getpid() << "." << std::hex << std::random_device{}();
    return name.str();
}

// Makes the rename itself durable. Best effort: the PNG is complete either way.
void syncParentFolder(const std::string& path) {
    std::filesystem::path parent = std::filesystem::path(path).parent_path();
    int fd = ::open(parent.empty() ? "." : parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    fsync(fd);
    ::close(fd);
}

// The IHDR chunk's width and height, checked before libpng reads on: png_read_info reads past
// IHDR (to the first IDAT), so a truncated file claiming 100000×100000 would otherwise fail
// as "truncated" instead of naming the limit. Leaves the file just after the signature.
void checkHeaderSize(const std::string& path, std::FILE* file) {
    unsigned char ihdr[16] = {}; // length (4), "IHDR" (4), width (4), height (4), big-endian
    long start = std::ftell(file);
    if (std::fread(ihdr, 1, sizeof ihdr, file) == sizeof ihdr && std::memcmp(ihdr + 4, "IHDR", 4) == 0) {
        auto be32 = [](const unsigned char* b) {
            return (long long)b[0] << 24 | (long long)b[1] << 16 | (long long)b[2] << 8 | (long long)b[3];
        };
        image_detail::checkImageSize(path, be32(ihdr + 8), be32(ihdr + 12));
    }
    std::fseek(file, start, SEEK_SET); // libpng reads IHDR again and reports what is wrong with it
}

} // namespace

Image readPng(const std::string& path) {
    File file = image_detail::openForReading(path);
    png_byte signature[kSignatureBytes] = {};
    if (std::fread(signature, 1, kSignatureBytes, file.get()) != kSignatureBytes ||
        png_sig_cmp(signature, 0, kSignatureBytes) != 0)
        throw inputError(path, 0, "not a PNG file");

    checkHeaderSize(path, file.get());

    PngFailure failure;
    PngReadStruct reader;
    reader.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &failure, onPngError, onPngWarning);
    if (reader.png) reader.info = png_create_info_struct(reader.png);
    if (!reader.info) throw inputError(path, 0, "out of memory");
    png_set_read_fn(reader.png, file.get(), readFromFile);
    png_set_sig_bytes(reader.png, int(kSignatureBytes));

    if (!readInfo(reader.png, reader.info)) throw inputError(path, 0, std::string("invalid PNG: ") + failure.message);
    png_uint_32 width = png_get_image_width(reader.png, reader.info);
    png_uint_32 height = png_get_image_height(reader.png, reader.info);
    image_detail::checkImageSize(path, width, height);

    Image image{int(width), int(height)};
    std::vector<png_bytep> rows = rowPointers(image.pixels.data(), image.width, image.height);
    if (!decodeRows(reader.png, reader.info, rows.data(), width))
        throw inputError(path, 0, std::string("invalid PNG: ") + failure.message);
    return image;
}

void writePng(const Image& image, const std::string& path) {
    auto failed = [&](const std::string& reason) { return backendError("cannot write PNG '" + path + "': " + reason); };
    if (image.empty() || image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
        throw failed("the image is empty or its pixel buffer does not match its size");

    std::string temporary = temporaryPathFor(path);
    // O_EXCL: never write into a file someone else created under the same name.
    int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) throw failed(std::strerror(errno));
    std::FILE* file = fdopen(fd, "wb");
    if (!file) {
        std::string reason = std::strerror(errno);
        ::close(fd);
        std::remove(temporary.c_str());
        throw failed(reason);
    }
    std::string reason = writeAndClose(image, file);
    if (reason.empty() && std::rename(temporary.c_str(), path.c_str()) != 0) reason = std::strerror(errno);
    if (!reason.empty()) {
        std::remove(temporary.c_str());
        throw failed(reason);
    }
    syncParentFolder(path);
}

std::vector<std::uint8_t> encodePng(const Image& image) {
    if (image.empty() || image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
        throw backendError("cannot encode PNG: the image is empty or its pixel buffer does not match its size");
    std::vector<std::uint8_t> bytes;
    try {
        bytes.reserve(std::size_t(image.width) * std::size_t(image.height) / 2 + 1024); // most fit: few copies
    } catch (const std::bad_alloc&) {
        throw backendError("cannot encode PNG: out of memory");
    }
    PngFailure failure;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &failure, onPngError, onPngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    bool ok = info != nullptr;
    if (ok) {
        // libpng only reads through the row pointers when it writes; the cast drops const for its C API.
        std::vector<png_bytep> rows =
            rowPointers(const_cast<std::uint8_t*>(image.pixels.data()), image.width, image.height);
        png_set_write_fn(png, &bytes, appendToBytes, noFlush);
        ok = encode(png, info, rows.data(), image);
    }
    png_destroy_write_struct(&png, &info);
    if (!ok) throw backendError("cannot encode PNG: " + (info ? failure.message : std::string("out of memory")));
    return bytes;
}

} // namespace phong
