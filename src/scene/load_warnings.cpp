// One warning line per kind (see load_warnings.hpp).
#include "scene/load_warnings.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <iostream>

namespace phong {

void LoadWarnings::warn(const std::string& file, int line, const std::string& kind, const std::string& what) {
    if (options_.strict) throw inputError(file, line, what);
    auto same = [&](const Kind& k) { return k.file == file && k.kind == kind; };
    if (auto it = std::find_if(kinds_.begin(), kinds_.end(), same); it != kinds_.end()) {
        ++it->count;
        return;
    }
    kinds_.push_back({file, kind, what, line, 1});
}

void LoadWarnings::flush() {
    for (const Kind& k : kinds_) {
        std::string text = (k.line > 0 ? k.file + ":" + std::to_string(k.line) : k.file) + ": warning: " + k.what;
        if (k.count > 1) text += " (" + std::to_string(k.count) + " times, first here)";
        if (options_.onWarning)
            options_.onWarning(text);
        else
            std::cerr << text << '\n';
    }
    kinds_.clear();
}

} // namespace phong
