// What the OBJ and MTL readers share: the text of a file as numbered statements, and strict
// numbers. Consumes a file's bytes; produces `keyword args…` statements with their line
// numbers, so that every error can say `FILE:LINE: what is wrong`.
#pragma once

#include <phong/error.hpp>

#include <glm/glm.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace phong::obj {

// One logical line. `#` starts a comment anywhere on a physical line; a physical line that
// then ends in `\` continues on the next one.
struct Statement {
    int line = 0; // the first physical line, 1-based
    std::string_view keyword;
    std::vector<std::string_view> args; // whitespace-separated
    std::string_view rest;              // everything after the keyword, trimmed: names with spaces
};

// Reads the whole file into `text`; on failure returns false and says why (strerror).
bool readWholeFile(const std::string& path, std::string& text, std::string& reason);

// A file's bytes for parsing, within kMaxFileBytes: a regular file is mapped read-only for
// finding chunk boundaries (text()), and each chunk's bytes are read (pread) into a buffer of
// the chunk's that is reused: no page of the 100 MB file stays resident, and no page fault,
// populate or unmap (with its TLB flush on every core) per chunk — those were 12 % of a load.
// Anything else (a pipe, a device) is read whole as readWholeFile reads, and chunks are views.
class FileText {
  public:
    FileText() = default;
    ~FileText();
    FileText(const FileText&) = delete;
    FileText& operator=(const FileText&) = delete;
    bool open(const std::string& path, std::string& reason); // false: `reason` says why
    std::string_view text() const;
    // Drops the mapped pages wholly before text()[upTo] from memory (they are read again from
    // the file if touched); nothing for read text.
    void release(std::size_t upTo);
    // text()[begin, end) into `out`: read into `buffer` (grown as needed) for a mapped file, a
    // view of the text otherwise. false (and `reason`) when the file can no longer be read.
    bool read(std::size_t begin, std::size_t end, std::vector<char>& buffer, std::string_view& out,
              std::string& reason) const;

  private:
    void* map_ = nullptr;
    int fd_ = -1; // kept open while mapped, for read
    std::size_t size_ = 0;
    std::size_t released_ = 0;
    std::string read_;
};

class StatementReader {
  public:
    // A UTF-8 byte-order mark at the start (Windows editors write one) is skipped; the
    // reader's owner decides whether to warn (hadByteOrderMark).
    StatementReader(std::string path, std::string text);      // owns the text
    StatementReader(std::string path, std::string_view text); // the caller keeps it alive
    // A part of a file that starts at a statement, after `linesBefore` lines (no BOM there).
    StatementReader(std::string path, std::string_view text, int linesBefore);
    StatementReader(const StatementReader&) = delete;
    StatementReader& operator=(const StatementReader&) = delete;
    bool hadByteOrderMark() const { return bom_; }

    // The next non-empty statement; false at the end. Views stay valid until the next call.
    bool next(Statement& out);

    const std::string& path() const { return path_; }
    Error error(const Statement& at, const std::string& what) const { return inputError(path_, at.line, what); }

    // A finite float that is the whole token: std::from_chars, so no locale, no silent zero for
    // junk ("1.0x"), and no NaN or infinity ("nan", "1e999").
    float number(const Statement& at, std::string_view token) const;
    glm::vec3 vec3(const Statement& at, std::size_t first) const; // args[first..first+2]

  private:
    bool nextPhysicalLine(std::string_view& line);

    std::string path_;
    std::string owned_;
    std::string_view text_; // owned_, or the caller's
    std::size_t pos_ = 0;
    int lineNumber_ = 0;
    bool bom_ = false;
    std::string joined_; // a statement continued over several lines
};

std::vector<std::string_view> splitWhitespace(std::string_view text);

} // namespace phong::obj
