// The OBJ reader's parallel first pass (see obj_chunks.hpp). Each function here accepts only
// what it is sure the statement reader would accept the same way; on anything else it gives up
// on the chunk (plain = false), and the chunk is read again by the reference path.

#include "scene/obj_chunks.hpp"

#include "scene/polygon.hpp"

#include <phong/limits.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace phong::obj {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// After a token: whitespace, the line's end or the chunk's end.
bool endsToken(const char* p, const char* end) { return p == end || *p == '\n' || isSpace(*p); }

void skipSpaces(const char*& p, const char* end) {
    while (p < end && isSpace(*p)) ++p;
}

// A physical line continues when, without its comment and trailing blanks, it ends in '\'.
bool continues(std::string_view line) {
    if (std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    while (!line.empty() && isSpace(line.back())) line.remove_suffix(1);
    return !line.empty() && line.back() == '\\';
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// "[-]digits[.digits]", 9 digits at most: m / 10^k is one correctly rounded division of two
// exact floats when m ≤ 2^24 and k ≤ 10 (Clinger's fast path), so it is bit for bit what
// from_chars gives. false: from_chars decides (exponents, long mantissas, ".5", "5.").
bool simpleDecimal(const char*& p, const char* end, float& out) {
    static constexpr float kPow10[] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f};
    const char* q = p + (p < end && *p == '-' ? 1 : 0);
    std::uint32_t m = 0;
    int digits = 0, fraction = 0;
    for (; q < end && isDigit(*q); ++q, ++digits) m = m * 10 + std::uint32_t(*q - '0');
    if (digits == 0 || digits > 9) return false;
    if (q < end && *q == '.') {
        ++q;
        for (; q < end && isDigit(*q); ++q, ++fraction) m = m * 10 + std::uint32_t(*q - '0');
        if (fraction == 0 || digits + fraction > 9) return false;
    }
    if (m > (1u << 24) || !endsToken(q, end)) return false;
    float value = float(m) / kPow10[fraction];
    out = *p == '-' ? -value : value;
    p = q;
    return true;
}

constexpr std::string_view kIgnored[] = {"g",   "o",          "s",         "l",     "p",        "mg",
                                         "lod", "shadow_obj", "trace_obj", "bevel", "c_interp", "d_interp"};

class ChunkParser {
  public:
    ChunkParser(const char* p, const char* end, ChunkParse& out) : p_(p), end_(end), out_(out) {}

    void run() {
        while (out_.plain && p_ < end_) line();
    }

  private:
    void line() {
        skipSpaces(p_, end_);
        if (p_ == end_) return;
        if (*p_ == '\n') return newline();
        if (*p_ == '#') return skipLine();
        const char* k = p_;
        while (p_ < end_ && *p_ != '\n' && !isSpace(*p_)) ++p_;
        std::string_view keyword(k, std::size_t(p_ - k));
        bool ok = keyword == "v"        ? vertex(3, 4, 4, out_.positions) // 6 (a colour): the statement reader
                  : keyword == "vt"     ? uv()
                  : keyword == "vn"     ? vertex(3, 3, 3, out_.normals)
                  : keyword == "f"      ? face()
                  : keyword == "usemtl" ? useMaterial()
                                        : ignored(keyword);
        if (ok) skipSpaces(p_, end_);
        if (!ok || (p_ < end_ && *p_ != '\n')) {
            out_.plain = false;
            return;
        }
        if (p_ < end_) newline();
    }

    void newline() {
        ++p_;
        ++out_.lines;
    }

    void skipLine() {
        const void* nl = std::memchr(p_, '\n', std::size_t(end_ - p_));
        p_ = nl ? static_cast<const char*>(nl) : end_;
        if (p_ < end_) newline();
    }

    // Up to `most` + 1 finite numbers (the + 1 tells "too many"); false on anything else.
    int numbers(float* x, int most) {
        int n = 0;
        for (;;) {
            skipSpaces(p_, end_);
            if (p_ == end_ || *p_ == '\n') return n;
            if (n > most) return -1;
            if (simpleDecimal(p_, end_, x[n])) {
                ++n;
                continue;
            }
            auto [next, ec] = std::from_chars(p_, end_, x[n]);
            if (ec != std::errc() || !endsToken(next, end_) || !std::isfinite(x[n])) return -1;
            p_ = next;
            ++n;
        }
    }

    bool vertex(int a, int b, int c, std::vector<glm::vec3>& to) {
        float x[8];
        int n = numbers(x, 6);
        if (n != a && n != b && n != c) return false;
        glm::vec3 p{x[0], x[1], x[2]};
        to.push_back(&to == &out_.normals ? unitOrZero(p) : p);
        return true;
    }

    bool uv() {
        float x[8];
        int n = numbers(x, 6);
        if (n != 2 && n != 3) return false;
        out_.uvs.push_back({x[0], 1.0f - x[1]});
        return true;
    }

    // 1 to 9 digits, optionally negative, not zero (so it fits and needs no overflow check).
    bool index(std::int64_t& i) {
        bool negative = p_ < end_ && *p_ == '-';
        const char* d = p_ + (negative ? 1 : 0);
        const char* q = d;
        std::int64_t value = 0;
        while (q < end_ && q - d < 10 && *q >= '0' && *q <= '9') value = value * 10 + (*q++ - '0');
        if (q == d || q - d > 9 || value == 0) return false;
        p_ = q;
        i = negative ? -value : value;
        return true;
    }

    // A corner's index of kind k (0 v, 1 vt, 2 vn), given the `before` elements of that kind
    // the chunk read before the face. A relative one stays negative and above kAbsent: |i| <
    // 10^9 and `before` < the file's bytes / 2 (a statement has 2 bytes at least) ≤ 2^29.
    static_assert(kMaxFileBytes / 2 <= (std::uint64_t(1) << 29) && -kRelative - (1 << 29) > 0);
    RawIndex raw(std::int64_t i, std::int64_t before, std::size_t k) {
        std::int64_t& needed = out_.needed[k];
        if (i > 0) {
            needed = std::max(needed, i - before);
            return RawIndex(i - 1);
        }
        needed = std::max(needed, -(before + i));
        return RawIndex(kRelative + before + i);
    }

    // v, v/vt, v//vn or v/vt/vn into c (0: absent; a trailing '/' warns: the reference
    // path's business); `form` says which indices are there (bit 0 vt, bit 1 vn).
    bool corner(std::int64_t (&c)[3], int& form) {
        c[1] = c[2] = 0;
        if (!index(c[0])) return false;
        if (p_ < end_ && *p_ == '/') {
            ++p_;
            bool noVt = p_ < end_ && *p_ == '/';
            if (!noVt && !index(c[1])) return false;
            if (p_ < end_ && *p_ == '/') {
                ++p_;
                if (!index(c[2])) return false;
            } else if (noVt) {
                return false;
            }
        }
        form = (c[1] ? 1 : 0) | (c[2] ? 2 : 0);
        return endsToken(p_, end_);
    }

    // The mixed-form check compares flags: reading back what push_back had just stored stalled
    // the parser (and a memcpy of the face's corners compiles to a slow `rep movs`).
    bool face() {
        const std::int64_t before[3] = {std::int64_t(out_.positions.size()), std::int64_t(out_.uvs.size()),
                                        std::int64_t(out_.normals.size())};
        std::size_t n = 0;
        int firstForm = -1;
        for (;;) {
            skipSpaces(p_, end_);
            if (p_ == end_ || *p_ == '\n') break;
            std::int64_t c[3];
            int form = 0;
            // Over kMaxEarClippedCorners a concave polygon warns (with its line): the reference path's.
            if (n == kMaxEarClippedCorners || !corner(c, form)) return false;
            if (firstForm >= 0 && form != firstForm) return false; // mixed forms: an error
            firstForm = form;
            for (std::size_t k = 0; k < 3; ++k) out_.corners.push_back(c[k] ? raw(c[k], before[k], k) : kAbsent);
            ++n;
        }
        if (n < 3 || out_.corners.size() / 3 > UINT32_MAX) return false;
        out_.faceEnds.push_back(std::uint32_t(out_.corners.size() / 3));
        out_.triangles += n - 2;
        return true;
    }

    // The rest of the line is the name; a comment or '\' there is the reference path's.
    bool useMaterial() {
        skipSpaces(p_, end_);
        const char* name = p_;
        while (p_ < end_ && *p_ != '\n' && *p_ != '#' && *p_ != '\\') ++p_;
        const char* last = p_;
        while (last > name && isSpace(last[-1])) --last;
        if (last == name || (p_ < end_ && *p_ != '\n')) return false;
        out_.materials.push_back(
            {out_.faceEnds.size(), int(out_.lines), std::string_view(name, std::size_t(last - name))});
        return true;
    }

    bool ignored(std::string_view keyword) {
        if (std::find(std::begin(kIgnored), std::end(kIgnored), keyword) == std::end(kIgnored)) return false;
        const char* start = p_;
        const void* nl = std::memchr(p_, '\n', std::size_t(end_ - p_));
        p_ = nl ? static_cast<const char*>(nl) : end_;
        return !continues(std::string_view(start, std::size_t(p_ - start)));
    }

    const char* p_;
    const char* end_;
    ChunkParse& out_;
};

} // namespace

glm::vec3 unitOrZero(glm::vec3 normal) {
    float length = glm::length(normal);
    return length > 0.0f ? normal / length : glm::vec3(0.0f);
}

namespace {

// The end of the chunk that starts at b, seeking the '\n' that ends a statement at or after nl
// (after a line that does not continue with `\`) in the whole text.
std::size_t chunkEnd(std::string_view text, std::size_t b, std::size_t nl) {
    for (;;) {
        nl = nl < text.size() ? text.find('\n', nl) : std::string_view::npos;
        if (nl == std::string_view::npos) return text.size();
        std::size_t start = text.rfind('\n', nl == 0 ? 0 : nl - 1);
        start = start == std::string_view::npos || start < b || start == nl ? b : start + 1;
        if (!continues(text.substr(start, nl - start))) return nl + 1;
        ++nl;
    }
}

// chunkEnd from a window w = text[lo, lo + w.size()) of a text of `size` bytes (lo ≥ b, lo ≤
// nl): false when the answer needs bytes outside the window.
bool chunkEndIn(std::string_view w, std::size_t lo, std::size_t size, std::size_t b, std::size_t nl, std::size_t& end) {
    for (;;) {
        if (nl >= size) return end = size, true;
        if (nl - lo >= w.size()) return false;
        std::size_t at = w.find('\n', nl - lo);
        if (at == std::string_view::npos) return lo + w.size() == size ? (end = size, true) : false;
        nl = lo + at;
        std::size_t newline = w.substr(0, at).rfind('\n');             // the last '\n' in [lo, nl)
        if (newline == std::string_view::npos && lo > b) return false; // the line starts before the window
        std::size_t start = newline == std::string_view::npos ? b : lo + newline + 1;
        if (!continues(w.substr(start - lo, nl - start))) return end = nl + 1, true;
        ++nl;
    }
}

} // namespace

std::vector<ChunkSpan> splitChunks(const FileText& file, std::size_t begin, std::size_t chunkBytes) {
    // Each boundary is sought in the 8 KB read around it (touching the map there cost a page
    // fault per chunk, 3 % of a load); only a line longer than that is sought in the map.
    constexpr std::size_t kWindow = 4096;
    std::string_view text = file.text();
    std::vector<ChunkSpan> spans;
    std::vector<char> buffer;
    std::string reason;
    for (std::size_t b = begin, e = 0; b < text.size(); b = e) {
        std::size_t nl = b + std::max<std::size_t>(chunkBytes, 1) - 1;
        std::size_t lo = nl > b + kWindow ? nl - kWindow : b;
        std::string_view w;
        if (nl >= text.size())
            e = text.size();
        else if (!file.read(lo, std::min(text.size(), nl + kWindow), buffer, w, reason) ||
                 !chunkEndIn(w, lo, text.size(), b, nl, e))
            e = chunkEnd(text, b, nl);
        spans.push_back({b, e});
    }
    return spans;
}

void parseChunk(ChunkParse& out) {
    out.plain = true;
    out.lines = out.triangles = 0;
    out.needed = {0, 0, 0};
    for (auto* v : {&out.positions, &out.normals}) v->clear();
    out.uvs.clear();
    out.corners.clear();
    out.faceEnds.clear();
    out.materials.clear();
    ChunkParser(out.text.data(), out.text.data() + out.text.size(), out).run();
    if (!out.plain) out.lines = std::size_t(std::count(out.text.begin(), out.text.end(), '\n')); // all that is of use
}

} // namespace phong::obj
