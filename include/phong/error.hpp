// Error: every failure a user can cause or meet, with the exit code of DESIGN.md §3.
#pragma once

#include <stdexcept>
#include <string>

namespace phong {

enum class ExitCode : int { Ok = 0, Usage = 2, BadInput = 3, Backend = 4 };

class Error : public std::runtime_error {
public:
    Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ExitCode code() const { return code_; }

private:
    ExitCode code_;
};

// `--flag: what is wrong (accepted values)` — exit 2.
inline Error usageError(const std::string& message) { return Error(ExitCode::Usage, message); }
// `FILE:LINE: what is wrong` (line 0 = the file as a whole) — exit 3.
inline Error inputError(const std::string& file, int line, const std::string& what) {
    return Error(ExitCode::BadInput, line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what);
}
// What was tried and why it failed — exit 4.
inline Error backendError(const std::string& message) { return Error(ExitCode::Backend, message); }

} // namespace phong
