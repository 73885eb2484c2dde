// Statements and numbers for the OBJ and MTL readers (see obj_parse.hpp).

#include "scene/obj_parse.hpp"

#include <phong/limits.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phong::obj {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view trim(std::string_view s) {
    while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
    return s;
}

} // namespace

std::vector<std::string_view> splitWhitespace(std::string_view text) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && isSpace(text[i])) ++i;
        std::size_t start = i;
        while (i < text.size() && !isSpace(text[i])) ++i;
        if (i > start) words.push_back(text.substr(start, i - start));
    }
    return words;
}

bool readWholeFile(const std::string& path, std::string& text, std::string& reason) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
    struct stat info {};
    if (!file || fstat(fileno(file.get()), &info) != 0) {
        reason = std::strerror(errno);
        return false;
    }
    if (S_ISDIR(info.st_mode)) { // fopen() opens a folder on Linux; reading it fails later, less clearly
        reason = std::strerror(EISDIR);
        return false;
    }
    // kMaxFileBytes: from the size up front, and while reading for pipes and devices (/dev/zero).
    auto overLimit = [&] {
        reason = "the file is larger than the limit of " + std::to_string(kMaxFileBytes) + " bytes (kMaxFileBytes)";
        return false;
    };
    if (std::uint64_t(info.st_size) > kMaxFileBytes) return overLimit();
    text.clear();
    char buffer[1 << 16];
    std::size_t got;
    while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        text.append(buffer, got);
        if (text.size() > kMaxFileBytes) return overLimit();
    }
    if (std::ferror(file.get())) {
        reason = std::strerror(errno);
        return false;
    }
    return true;
}

StatementReader::StatementReader(std::string path, std::string text)
    : path_(std::move(path)), owned_(std::move(text)), text_(owned_) {
    bom_ = text_.starts_with("\xEF\xBB\xBF");
    pos_ = bom_ ? 3 : 0;
}

StatementReader::StatementReader(std::string path, std::string_view text) : path_(std::move(path)), text_(text) {
    bom_ = text_.starts_with("\xEF\xBB\xBF");
    pos_ = bom_ ? 3 : 0;
}

StatementReader::StatementReader(std::string path, std::string_view text, int linesBefore)
    : path_(std::move(path)), text_(text), lineNumber_(linesBefore) {}

FileText::~FileText() {
    if (map_) munmap(map_, size_);
    if (fd_ >= 0) ::close(fd_);
}

bool FileText::open(const std::string& path, std::string& reason) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat info {};
    bool regular = fd >= 0 && fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && info.st_size > 0 &&
                   std::uint64_t(info.st_size) <= kMaxFileBytes;
    if (regular) {
        void* map = mmap(nullptr, std::size_t(info.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
        if (map != MAP_FAILED) map_ = map, size_ = std::size_t(info.st_size), fd_ = fd, fd = -1;
    }
    if (fd >= 0) ::close(fd);
    return map_ ? true : readWholeFile(path, read_, reason); // and its messages for every other case
}

void FileText::release(std::size_t upTo) {
    const std::size_t page = std::size_t(sysconf(_SC_PAGESIZE));
    std::size_t end = std::min(upTo, size_) / page * page;
    if (!map_ || end <= released_) return;
    madvise(static_cast<char*>(map_) + released_, end - released_, MADV_DONTNEED); // a hint: failure is harmless
    released_ = end;
}

bool FileText::read(std::size_t begin, std::size_t end, std::vector<char>& buffer, std::string_view& out,
                    std::string& reason) const {
    if (!map_) {
        out = std::string_view(read_).substr(begin, end - begin);
        return true;
    }
    if (buffer.size() < end - begin) buffer.resize(end - begin); // (never shrunk: no refill when reused)
    for (std::size_t done = 0; done < end - begin;) {
        ssize_t got = ::pread(fd_, buffer.data() + done, end - begin - done, off_t(begin + done));
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) {
            reason = got < 0 ? std::strerror(errno) : "the file was truncated while being read";
            return false;
        }
        done += std::size_t(got);
    }
    out = std::string_view(buffer.data(), end - begin);
    return true;
}

std::string_view FileText::text() const {
    return map_ ? std::string_view(static_cast<const char*>(map_), size_) : std::string_view(read_);
}

bool StatementReader::nextPhysicalLine(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string::npos) end = text_.size();
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++lineNumber_;
    if (std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    return true;
}

bool StatementReader::next(Statement& out) {
    std::string_view line;
    while (nextPhysicalLine(line)) {
        int first = lineNumber_;
        if (!line.empty() && line.back() == '\\') {
            joined_.assign(line.substr(0, line.size() - 1));
            std::string_view more;
            while (nextPhysicalLine(more)) {
                bool continues = !more.empty() && more.back() == '\\';
                joined_ += ' ';
                joined_.append(continues ? more.substr(0, more.size() - 1) : more);
                if (!continues) break;
            }
            line = trim(joined_);
        }
        if (line.empty()) continue;
        std::size_t split = 0;
        while (split < line.size() && !isSpace(line[split])) ++split;
        out.line = first;
        out.keyword = line.substr(0, split);
        out.rest = trim(line.substr(split));
        out.args = splitWhitespace(out.rest);
        return true;
    }
    return false;
}

float StatementReader::number(const Statement& at, std::string_view token) const {
    std::string_view digits = token;
    // strtod's leading '+' appears in some exporters' output; from_chars does not take it.
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+') digits.remove_prefix(1);
    const char* last = digits.data() + digits.size();
    float value = 0.0f;
    auto [end, ec] = std::from_chars(digits.data(), last, value);
    // from_chars also says "out of range" for underflow, and 1e-50 is a fine zero (end still
    // points past the number then); only overflow is an error.
    if (ec == std::errc::result_out_of_range) {
        std::size_t exponent = digits.find_first_of("eE");
        bool underflow =
            exponent != std::string_view::npos && exponent + 1 < digits.size() && digits[exponent + 1] == '-';
        value = underflow ? 0.0f : INFINITY;
        ec = std::errc();
    }
    if (ec != std::errc() || end != last) throw error(at, "bad number '" + std::string(token) + "'");
    if (!std::isfinite(value)) throw error(at, "number '" + std::string(token) + "' is not finite");
    return value;
}

glm::vec3 StatementReader::vec3(const Statement& at, std::size_t first) const {
    return {number(at, at.args[first]), number(at, at.args[first + 1]), number(at, at.args[first + 2])};
}

} // namespace phong::obj
