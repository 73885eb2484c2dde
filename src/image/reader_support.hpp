// What the image readers share: opening a file with a user-facing error, and the size limit
// that is checked from the header before a single pixel is allocated.
#pragma once

#include "image/png.hpp"

#include <phong/error.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <sys/stat.h>

namespace phong::image_detail {

struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// fopen() happily opens a directory on Linux; reject it here so that the message says why.
inline File openForReading(const std::string& path) {
    File file(std::fopen(path.c_str(), "rb"));
    if (!file) throw inputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    struct stat info {};
    if (fstat(fileno(file.get()), &info) == 0 && S_ISDIR(info.st_mode))
        throw inputError(path, 0, std::string("cannot open: ") + std::strerror(EISDIR));
    return file;
}

// Header sizes are untrusted: a 100000×100000 header must not make us allocate 40 GB.
inline void checkImageSize(const std::string& path, long long width, long long height) {
    if (width <= 0 || height <= 0) throw inputError(path, 0, "image has no pixels");
    if (width > kMaxTextureSide || height > kMaxTextureSide || width * height > kMaxTexturePixels)
        throw inputError(path, 0,
                         "image is " + std::to_string(width) + "x" + std::to_string(height) +
                             " pixels, over the limit of " + std::to_string(kMaxTextureSide) + " per side and " +
                             std::to_string(kMaxTexturePixels) + " in all");
}

} // namespace phong::image_detail
