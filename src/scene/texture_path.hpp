// Texture names as exporters write them → a file on this machine. Consumes a map's name as
// written in an MTL (Windows backslashes, an absolute `C:\…` path from the artist's disk,
// letter case that differs from the file's) and the library's folder; produces the path of
// the file it most likely means and, when that is not the name as written, why (for the
// one-line warning). Nothing found: an empty path.
#pragma once

#include <string>

namespace phong::obj {

struct TextureFile {
    std::string path;     // empty: no such file
    std::string replaced; // non-empty: how the written name was changed to find it
};

TextureFile findTextureFile(const std::string& folder, const std::string& written);

} // namespace phong::obj
