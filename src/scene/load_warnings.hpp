// What a loader skipped or replaced, said once per kind. Consumes the warnings a loader meets
// (file, line, kind, text); produces one line `FILE:LINE: warning: text` per kind and file,
// naming the first line and how many there were, or — with LoadOptions::strict — the exit-3
// inputError the first one would have been (README, "What phong loads").
#pragma once

#include "scene/assets.hpp"

#include <string>
#include <vector>

namespace phong {

class LoadWarnings {
  public:
    explicit LoadWarnings(const LoadOptions& options) : options_(options) {}
    LoadWarnings(const LoadWarnings&) = delete;
    LoadWarnings& operator=(const LoadWarnings&) = delete;
    ~LoadWarnings() { flush(); } // a load that throws still says what it had skipped so far

    bool strict() const { return options_.strict; }

    // `kind` groups the warnings counted as one (e.g. "free-form curv"); `what` is the first
    // one's text. Strict: throws inputError(file, line, what).
    void warn(const std::string& file, int line, const std::string& kind, const std::string& what);

    // Hands each kind's line to LoadOptions::onWarning (stderr when unset), once.
    void flush();

  private:
    struct Kind {
        std::string file, kind, what;
        int line = 0;
        std::size_t count = 0;
    };
    const LoadOptions& options_;
    std::vector<Kind> kinds_; // in order of first appearance
};

} // namespace phong
