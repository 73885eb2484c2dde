// ByteReader: a file read front to back by phong's own strict readers (TGA, BMP). Consumes
// the file in 64 KiB blocks; produces exactly the bytes asked for, or an inputError naming
// the part of the file that was cut short (`FILE: truncated TGA pixel data: the file ends at
// byte N`). Nothing is allocated from a header's word: the caller checks sizes first, and
// `require` checks that the file holds what the header promises before the image is made.
#pragma once

#include "image/reader_support.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace phong::image_detail {

class ByteReader {
  public:
    explicit ByteReader(const std::string& path) : path_(path), file_(openForReading(path)) {
        struct stat info {};
        if (fstat(fileno(file_.get()), &info) == 0 && S_ISREG(info.st_mode)) size_ = std::uint64_t(info.st_size);
    }

    const std::string& path() const { return path_; }
    std::uint64_t offset() const { return offset_; }

    [[noreturn]] void fail(const std::string& what) const { throw inputError(path_, 0, what); }

    // `n` bytes into `out`; `what` names the part of the file for the message.
    void read(void* out, std::size_t n, const char* what) {
        auto* to = static_cast<std::uint8_t*>(out);
        while (n > 0) {
            if (next_ == end_ && !refill()) truncated(what);
            const std::size_t take = std::min(n, std::size_t(end_ - next_));
            std::memcpy(to, buffer_.data() + next_, take);
            next_ += take, to += take, n -= take, offset_ += take;
        }
    }

    std::uint8_t byte(const char* what) {
        if (next_ == end_ && !refill()) truncated(what);
        ++offset_;
        return buffer_[next_++];
    }

    // The next `n` bytes must be in the file: checked from its size before the caller
    // allocates for them, so that a 30-byte file cannot claim 256 MiB of pixels. (Files
    // whose size is unknown, pipes, are checked by the reads alone.)
    void require(std::uint64_t n, const char* what) {
        if (size_ != kUnknown && (offset_ > size_ || n > size_ - offset_)) {
            offset_ = size_;
            truncated(what);
        }
    }

    // Moves forward to `target` (≥ offset()). Past the end is not an error until a read.
    void seek(std::uint64_t target) {
        const std::uint64_t buffered = end_ - next_;
        if (target - offset_ <= buffered) {
            next_ += std::size_t(target - offset_);
        } else {
            if (fseeko(file_.get(), off_t(target), SEEK_SET) != 0)
                fail("cannot seek: " + std::string(std::strerror(errno)));
            next_ = end_ = 0;
        }
        offset_ = target;
    }

  private:
    bool refill() {
        next_ = 0;
        end_ = std::fread(buffer_.data(), 1, buffer_.size(), file_.get());
        if (end_ == 0 && std::ferror(file_.get())) fail("cannot read: " + std::string(std::strerror(errno)));
        return end_ > 0;
    }

    [[noreturn]] void truncated(const char* what) const {
        fail(std::string("truncated ") + what + ": the file ends at byte " + std::to_string(offset_));
    }

    std::string path_;
    File file_;
    std::array<std::uint8_t, 64 * 1024> buffer_{};
    std::size_t next_ = 0, end_ = 0;
    std::uint64_t offset_ = 0; // of the next byte read, from the start of the file
    static constexpr std::uint64_t kUnknown = ~std::uint64_t(0);
    std::uint64_t size_ = kUnknown;
};

inline unsigned le16(const std::uint8_t* p) { return unsigned(p[0]) | unsigned(p[1]) << 8; }
inline std::uint32_t le32(const std::uint8_t* p) { return std::uint32_t(le16(p)) | std::uint32_t(le16(p + 2)) << 16; }

// Rows were decoded in file order; bottom-up files (TGA's default, BMP's positive height) put
// the bottom row first, and phong's Images are top row first.
inline void flipRows(Image& image) {
    const std::size_t stride = std::size_t(image.width) * 4;
    for (int y = 0; y < image.height / 2; ++y)
        std::swap_ranges(image.pixels.begin() + std::ptrdiff_t(y * stride),
                         image.pixels.begin() + std::ptrdiff_t((y + 1) * stride),
                         image.pixels.begin() + std::ptrdiff_t((image.height - 1 - y) * stride));
}

} // namespace phong::image_detail
