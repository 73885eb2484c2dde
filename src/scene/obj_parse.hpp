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

// A file's bytes for parsing, within kMaxFileBytes: a regular file is mapped read-only (no
// copy: reading a 100 MB OBJ into a string spent half of the load in memmove and the page
// faults of fresh memory); anything else (a pipe, a device) is read as readWholeFile reads.
// The map is not populated up front: the OBJ reader touches it chunk by chunk and hands back
// (release) what it has read, so that a 100 MB file never is 100 MB of resident memory.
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
    // Maps text()[begin, end) in one call (fewer page faults than touching it page by page).
    void populate(std::size_t begin, std::size_t end) const;

  private:
    void* map_ = nullptr;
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
