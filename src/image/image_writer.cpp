// Output by name: picks the encoder from the extension, encodes into memory (libpng,
// libjpeg-turbo, OpenEXR), then one atomic write (atomic_file.hpp) or one write to stdout.
#include "image/image_writer.hpp"

#include "image/atomic_file.hpp"
#include "image/exr.hpp"
#include "image/png.hpp"
#include "shading/phong.hpp"

#include <phong/error.hpp>

#include <jpeglib.h>
#include <png.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>
#include <vector>

namespace phong {

namespace {

using Bytes = std::vector<std::uint8_t>;

std::string lowerExtension(const std::string& path) {
    std::size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

const char* extensionsOf(ImageFormat f) {
    switch (f) {
    case ImageFormat::Png:
        return ".png";
    case ImageFormat::Jpeg:
        return ".jpg, .jpeg";
    case ImageFormat::Exr:
        return ".exr";
    }
    return "";
}

// [SECTION] PNG into memory (8- or 16-bit RGBA; 16-bit samples are big-endian, as PNG stores them)

struct PngSink {
    Bytes bytes;
    char message[200] = {};
    std::jmp_buf jump;
};

void onPngWrite(png_structp png, png_bytep data, png_size_t length) {
    auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
    sink->bytes.insert(sink->bytes.end(), data, data + length);
}

[[noreturn]] void onPngError(png_structp png, png_const_charp message) {
    auto* sink = static_cast<PngSink*>(png_get_error_ptr(png));
    std::snprintf(sink->message, sizeof sink->message, "%s", message);
    std::longjmp(sink->jump, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

// Automatic objects here are trivially destructible: a longjmp out of libpng skips nothing.
bool encodePngRows(png_structp png, png_infop info, PngSink& sink, int w, int h, int depth, png_bytepp rows) {
    if (setjmp(sink.jump)) return false;
    png_set_write_fn(png, &sink, onPngWrite, nullptr);
    png_set_IHDR(png, info, png_uint_32(w), png_uint_32(h), depth, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    return true;
}

// `samples`: w·h·4 rows of 1 byte (depth 8) or 2 big-endian bytes (depth 16) per channel.
Bytes encodePng(const std::string& path, int w, int h, int depth, Bytes& samples) {
    PngSink sink;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, onPngError, onPngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    std::vector<png_bytep> rows(static_cast<std::size_t>(h));
    std::size_t stride = std::size_t(w) * 4 * std::size_t(depth / 8);
    for (int y = 0; y < h; ++y) rows[std::size_t(y)] = samples.data() + std::size_t(y) * stride;
    bool ok = info && encodePngRows(png, info, sink, w, h, depth, rows.data());
    png_destroy_write_struct(&png, &info);
    if (!ok)
        throw backendError("cannot write PNG '" + path + "': " + (sink.message[0] ? sink.message : "out of memory"));
    return std::move(sink.bytes);
}

// [SECTION] JPEG into memory (RGB; alpha has no place in JPEG)

struct JpegFailure {
    jpeg_error_mgr manager; // first: libjpeg's pointer to it is a pointer to us
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX] = {};
};

[[noreturn]] void onJpegError(j_common_ptr cinfo) {
    auto* failure = reinterpret_cast<JpegFailure*>(cinfo->err);
    cinfo->err->format_message(cinfo, failure->message);
    std::longjmp(failure->jump, 1);
}

bool encodeJpegRows(jpeg_compress_struct& cinfo, JpegFailure& failure, const Bytes& rgb, int w, int h, int quality,
                    unsigned char** out, unsigned long* size) {
    if (setjmp(failure.jump)) return false;
    jpeg_create_compress(&cinfo);
    jpeg_mem_dest(&cinfo, out, size);
    cinfo.image_width = JDIMENSION(w);
    cinfo.image_height = JDIMENSION(h);
    cinfo.input_components = 3;
    cinfo.in_color_space = JCS_RGB;
    jpeg_set_defaults(&cinfo);
    jpeg_set_quality(&cinfo, quality, TRUE);
    jpeg_start_compress(&cinfo, TRUE);
    while (cinfo.next_scanline < cinfo.image_height) {
        // libjpeg only reads through the row pointer; its C API wants it non-const.
        JSAMPROW row = const_cast<JSAMPROW>(rgb.data() + std::size_t(cinfo.next_scanline) * std::size_t(w) * 3);
        jpeg_write_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_compress(&cinfo);
    return true;
}

Bytes encodeJpeg(const std::string& path, const Image& image, int quality) {
    Bytes rgb(std::size_t(image.width) * std::size_t(image.height) * 3);
    for (std::size_t i = 0, j = 0; j < rgb.size(); i += 4, j += 3) std::copy_n(&image.pixels[i], 3, &rgb[j]);
    jpeg_compress_struct cinfo{};
    JpegFailure failure;
    cinfo.err = jpeg_std_error(&failure.manager);
    failure.manager.error_exit = onJpegError;
    unsigned char* out = nullptr;
    unsigned long size = 0;
    bool ok = encodeJpegRows(cinfo, failure, rgb, image.width, image.height, quality, &out, &size);
    jpeg_destroy_compress(&cinfo);
    Bytes bytes = ok ? Bytes(out, out + size) : Bytes();
    std::free(out);
    if (!ok) throw backendError("cannot write JPEG '" + path + "': " + failure.message);
    return bytes;
}

// [SECTION] Output

void writeOut(const std::string& path, const Bytes& bytes, const char* what) {
    if (!isStandardOutput(path)) return writeFileAtomically(path, bytes, what);
    if (isatty(STDOUT_FILENO)) // checked before rendering too (imageFormatFor); stdout may change
        throw usageError("-o -: standard output is a terminal; redirect it, e.g. phong render -o - > out.png");
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0)
        throw backendError(std::string("cannot write ") + what + " to standard output: " + std::strerror(errno));
}

void checkSize(const std::string& path, int w, int h, std::size_t values, std::size_t perPixel) {
    if (w <= 0 || h <= 0 || values != std::size_t(w) * std::size_t(h) * perPixel)
        throw backendError("cannot write '" + path + "': the image is empty or its pixels do not match its size");
}

} // namespace

ImageFormat imageFormatFor(std::string_view flag, const std::string& path, std::span<const ImageFormat> accepted) {
    std::string ext = lowerExtension(path);
    ImageFormat format = ImageFormat::Png;
    bool known = true;
    if (isStandardOutput(path) || ext == ".png")
        format = ImageFormat::Png;
    else if (ext == ".jpg" || ext == ".jpeg")
        format = ImageFormat::Jpeg;
    else if (ext == ".exr")
        format = ImageFormat::Exr;
    else
        known = false;
    bool ok = known && std::find(accepted.begin(), accepted.end(), format) != accepted.end();
    if (isStandardOutput(path) && ok && isatty(STDOUT_FILENO))
        throw usageError(std::string(flag) + " -: standard output is a terminal; redirect it, e.g. -o - > out.png");
    if (ok) return format;
    std::string list;
    for (ImageFormat f : accepted) list += std::string(list.empty() ? "" : ", ") + extensionsOf(f);
    if (std::find(accepted.begin(), accepted.end(), ImageFormat::Png) != accepted.end())
        list += ", or - (PNG on stdout)";
    std::string what = ext.empty() ? "has no extension" : "has the extension " + ext;
    if (known) what = "is " + std::string(extensionsOf(format)) + ", which this command cannot write";
    throw usageError(std::string(flag) + ": '" + path + "' " + what + "; accepted: " + list);
}

Image toImage8(const FloatImage& f) {
    Image image(f.width, f.height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = shading::toUnorm8(f.rgba[i]);
    return image;
}

void writeImage(const Image& image, const std::string& path, ImageFormat format, const ImageWriteOptions& options) {
    checkSize(path, image.width, image.height, image.pixels.size(), 4);
    if (format == ImageFormat::Jpeg) return writeOut(path, encodeJpeg(path, image, options.quality), "JPEG");
    if (format == ImageFormat::Exr || options.bitDepth == 16) { // the 8-bit values, as floats
        FloatImage f{image.width, image.height, std::vector<float>(image.pixels.size())};
        for (std::size_t i = 0; i < f.rgba.size(); ++i) f.rgba[i] = float(image.pixels[i]) / 255.0f;
        return writeImage(f, path, format, options);
    }
    if (!isStandardOutput(path)) return writePng(image, path); // streams to its temporary file
    writeOut(path, phong::encodePng(image), "PNG");            // the same bytes as the file
}

void writeImage(const FloatImage& image, const std::string& path, ImageFormat format,
                const ImageWriteOptions& options) {
    checkSize(path, image.width, image.height, image.rgba.size(), 4);
    if (format == ImageFormat::Exr) {
        if (isStandardOutput(path)) throw usageError("-o -: standard output takes PNG only");
        return writeExr(path, image.width, image.height, image.rgba);
    }
    if (format == ImageFormat::Jpeg || options.bitDepth != 16)
        return writeImage(toImage8(image), path, format, options);
    Bytes samples(image.rgba.size() * 2);
    for (std::size_t i = 0; i < image.rgba.size(); ++i) {
        auto v = std::uint16_t(std::nearbyint(std::clamp(image.rgba[i], 0.0f, 1.0f) * 65535.0f));
        samples[2 * i] = std::uint8_t(v >> 8), samples[2 * i + 1] = std::uint8_t(v & 0xFF);
    }
    writeOut(path, encodePng(path, image.width, image.height, 16, samples), "PNG");
}

} // namespace phong
