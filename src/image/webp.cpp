// WebP through Debian's libwebp (libwebp-dev), where it was found at configure time.
//
// Consumes: a still WebP file, lossy (VP8, with or without an alpha chunk) or lossless (VP8L).
// Produces: an RGBA8 Image, top row first.
//
// The size is checked from the bitstream's header (WebPGetFeatures) before the image is
// allocated, and libwebp decodes straight into it. A build without libwebp compiles the same
// entry point, which refuses every file with one line saying why.

#include "image/png.hpp"
#include "image/reader_support.hpp"
#include "image/texture_formats.hpp"

#include <phong/error.hpp>
#include <phong/limits.hpp>

#include <vector>

#if PHONG_HAVE_WEBP
#include <webp/decode.h>
#endif

namespace phong {

#if PHONG_HAVE_WEBP
namespace {

// The whole file, read up to kMaxFileBytes (libwebp decodes from memory).
std::vector<std::uint8_t> readWhole(const std::string& path) {
    image_detail::File file = image_detail::openForReading(path);
    std::vector<std::uint8_t> bytes;
    std::uint8_t block[64 * 1024];
    while (std::size_t n = std::fread(block, 1, sizeof block, file.get())) {
        if (bytes.size() + n > kMaxFileBytes)
            throw inputError(path, 0,
                             "cannot open: the file is larger than the limit of " + std::to_string(kMaxFileBytes) +
                                 " bytes (kMaxFileBytes)");
        bytes.insert(bytes.end(), block, block + n);
    }
    if (std::ferror(file.get())) throw inputError(path, 0, std::string("cannot read: ") + std::strerror(errno));
    return bytes;
}

const char* describe(VP8StatusCode status) {
    switch (status) {
    case VP8_STATUS_NOT_ENOUGH_DATA:
        return "truncated WebP data";
    case VP8_STATUS_UNSUPPORTED_FEATURE:
        return "unsupported WebP feature";
    case VP8_STATUS_OUT_OF_MEMORY:
        return "out of memory decoding WebP";
    default:
        return "invalid WebP bitstream";
    }
}

} // namespace

Image readWebp(const std::string& path) {
    const std::vector<std::uint8_t> bytes = readWhole(path);
    WebPDecoderConfig config;
    if (!WebPInitDecoderConfig(&config)) throw inputError(path, 0, "libwebp version mismatch");
    if (VP8StatusCode s = WebPGetFeatures(bytes.data(), bytes.size(), &config.input); s != VP8_STATUS_OK)
        throw inputError(path, 0, describe(s));
    if (config.input.has_animation) throw inputError(path, 0, "animated WebP is not supported (a still image is)");
    image_detail::checkImageSize(path, config.input.width, config.input.height);

    Image image(config.input.width, config.input.height);
    config.output.colorspace = MODE_RGBA;
    config.output.is_external_memory = 1;
    config.output.u.RGBA.rgba = image.pixels.data();
    config.output.u.RGBA.stride = image.width * 4;
    config.output.u.RGBA.size = image.pixels.size();
    const VP8StatusCode s = WebPDecode(bytes.data(), bytes.size(), &config);
    WebPFreeDecBuffer(&config.output); // frees nothing of ours (external memory); the rule of the API
    if (s != VP8_STATUS_OK) throw inputError(path, 0, describe(s));
    return image;
}

#else

Image readWebp(const std::string& path) {
    image_detail::openForReading(path); // a missing file still says so first
    throw inputError(path, 0,
                     "WebP textures need libwebp, which was not found when phong was built "
                     "(scripts/install-deps.sh installs libwebp-dev)");
}

#endif

bool webpSupported() { return PHONG_HAVE_WEBP; }

std::string webpVersion() {
#if PHONG_HAVE_WEBP
    const int v = WebPGetDecoderVersion(); // 0xMMmmpp
    return std::to_string(v >> 16) + "." + std::to_string(v >> 8 & 0xff) + "." + std::to_string(v & 0xff);
#else
    return "absent (not found when phong was built: WebP textures are refused)";
#endif
}

} // namespace phong
