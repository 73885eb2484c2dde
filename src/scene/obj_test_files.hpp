// Test support for the OBJ/MTL tests: each test writes its own small files into a fresh
// temp folder and loads them from there.
#pragma once

#include "support/error_expect.hpp"
#include "support/image_expect.hpp"
#include "support/test_files.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace phong::testing {

using TextFiles = std::vector<std::pair<std::string, std::string>>; // relative path → contents

// A fresh folder named for the test, holding `files` (their sub-folders created).
inline std::filesystem::path writeFiles(const std::string& folder, const TextFiles& files) {
    std::filesystem::path dir = freshTempDir(folder);
    for (const auto& [name, text] : files) {
        std::filesystem::create_directories((dir / name).parent_path());
        writeText(dir / name, text);
    }
    return dir;
}

} // namespace phong::testing
