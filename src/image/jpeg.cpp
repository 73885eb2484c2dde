// JPEG through libjpeg-turbo.
//
// Consumes: a baseline or progressive JPEG file, grey, YCbCr/RGB or CMYK/YCCK.
// Produces: an RGBA8 Image (alpha 255), top row first.
//
// Strict like phong's other readers: libjpeg only *warns* about corrupt data (a truncated file
// decodes with its missing part grey), so here a warning fails the read as an error does.
// libjpeg reports errors by longjmp; as in png.cpp, each setjmp sits in a function whose
// automatic objects are trivially destructible and the pixel buffer is the caller's.

#include "image/png.hpp"
#include "image/reader_support.hpp"

#include <phong/error.hpp>

#include <jpeglib.h>

#include <csetjmp>
#include <cstdio>

namespace phong {
namespace {

// A progressive file may hold any number of scans, each one a pass over the whole image; a
// few kilobytes of them can keep a decoder busy for minutes. libjpeg-turbo's own tools cap
// them at this (TJPARAM_SCANLIMIT's recommendation); real encoders write about ten.
constexpr int kMaxScans = 500;

struct JpegErrors {
    jpeg_error_mgr manager; // first, so that libjpeg's pointer to it is a pointer to us
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX] = {};
};

[[noreturn]] void failWith(JpegErrors* errors, const char* message) {
    std::snprintf(errors->message, sizeof errors->message, "%s", message);
    std::longjmp(errors->jump, 1);
}

[[noreturn]] void onJpegError(j_common_ptr cinfo) {
    char message[JMSG_LENGTH_MAX];
    cinfo->err->format_message(cinfo, message);
    failWith(reinterpret_cast<JpegErrors*>(cinfo->err), message);
}

// level −1 is a warning (corrupt data); levels ≥ 0 are trace messages, which stay silent.
void onJpegMessage(j_common_ptr cinfo, int level) {
    if (level < 0) onJpegError(cinfo);
}

void onProgress(j_common_ptr cinfo) {
    auto* decompress = reinterpret_cast<j_decompress_ptr>(cinfo);
    if (decompress->input_scan_number > kMaxScans)
        failWith(reinterpret_cast<JpegErrors*>(cinfo->err), "too many progressive scans (over 500)");
}

struct JpegDecoder {
    jpeg_decompress_struct cinfo{}; // zeroed: destroying it before jpeg_create_decompress is safe
    JpegErrors errors;
    jpeg_progress_mgr progress{};
    ~JpegDecoder() { jpeg_destroy_decompress(&cinfo); }
};

bool readHeader(JpegDecoder& decoder, std::FILE* file) {
    decoder.cinfo.err = jpeg_std_error(&decoder.errors.manager);
    decoder.errors.manager.error_exit = onJpegError;
    decoder.errors.manager.emit_message = onJpegMessage;
    if (setjmp(decoder.errors.jump)) return false;
    jpeg_create_decompress(&decoder.cinfo);
    decoder.progress.progress_monitor = onProgress;
    decoder.cinfo.progress = &decoder.progress;
    jpeg_stdio_src(&decoder.cinfo, file);
    jpeg_read_header(&decoder.cinfo, TRUE);
    return true;
}

bool isCmyk(const jpeg_decompress_struct& cinfo) {
    return cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK;
}

// Decodes into `pixels` (width·height·4 bytes): RGBA directly (libjpeg-turbo's JCS_EXT_RGBA
// converts grey and YCbCr), or CMYK for the caller to convert.
bool decode(JpegDecoder& decoder, std::uint8_t* pixels) {
    jpeg_decompress_struct& cinfo = decoder.cinfo;
    if (setjmp(decoder.errors.jump)) return false;
    cinfo.out_color_space = isCmyk(cinfo) ? JCS_CMYK : JCS_EXT_RGBA;
    jpeg_start_decompress(&cinfo);
    if (cinfo.output_components != 4 || cinfo.output_width != cinfo.image_width ||
        cinfo.output_height != cinfo.image_height)
        failWith(&decoder.errors, "unexpected decoder output layout");
    while (cinfo.output_scanline < cinfo.output_height) {
        JSAMPROW row = pixels + std::size_t(cinfo.output_scanline) * cinfo.output_width * 4;
        jpeg_read_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_decompress(&cinfo);
    return true;
}

// Adobe's CMYK JPEGs (Photoshop writes them, and libjpeg marks CMYK it writes with the same
// APP14 marker) store inverted inks, 255 = no ink, so R = C·K/255; files without the marker
// store plain inks, R = (255 − C)(255 − K)/255.
void cmykToRgba(Image& image, bool inverted) {
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        std::uint8_t* p = &image.pixels[i];
        unsigned k = inverted ? p[3] : 255u - p[3];
        for (int c = 0; c < 3; ++c) {
            unsigned ink = inverted ? p[c] : 255u - p[c];
            p[c] = std::uint8_t((ink * k + 127) / 255);
        }
        p[3] = 255;
    }
}

} // namespace

Image readJpeg(const std::string& path) {
    image_detail::File file = image_detail::openForReading(path);
    JpegDecoder decoder;
    if (!readHeader(decoder, file.get()))
        throw inputError(path, 0, std::string("invalid JPEG: ") + decoder.errors.message);
    image_detail::checkImageSize(path, decoder.cinfo.image_width, decoder.cinfo.image_height);

    Image image{int(decoder.cinfo.image_width), int(decoder.cinfo.image_height)};
    if (!decode(decoder, image.pixels.data()))
        throw inputError(path, 0, std::string("invalid JPEG: ") + decoder.errors.message);
    if (isCmyk(decoder.cinfo)) cmykToRgba(image, decoder.cinfo.saw_Adobe_marker);
    return image;
}

} // namespace phong
