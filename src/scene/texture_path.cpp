// Finding a texture file an exporter named (see texture_path.hpp). Tried in order, each a
// fallback for the one before: the name as written; with `\` read as `/`; each component
// matched without regard to letter case; the file name alone in the library's folder (an
// absolute path from another machine, or a folder that was not shipped).
#include "scene/texture_path.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

namespace phong::obj {
namespace {

namespace fs = std::filesystem;

bool isFile(const fs::path& p) {
    std::error_code ec; // a name the file system refuses (too long, …) is simply not found
    return fs::is_regular_file(p, ec);
}

bool sameNoCase(const std::string& a, const std::string& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower((unsigned char)x) == std::tolower((unsigned char)y);
           });
}

// `relative` below `base`, each component matched ignoring case; empty if any is missing.
fs::path matchNoCase(const fs::path& base, const fs::path& relative) {
    fs::path at = base.empty() ? fs::path(".") : base;
    for (const fs::path& part : relative) {
        if (part == "." || part.empty()) continue;
        if (part == "..") {
            at /= part;
            continue;
        }
        std::error_code ec;
        if (fs::exists(at / part, ec)) {
            at /= part;
            continue;
        }
        fs::path found;
        for (fs::directory_iterator it(at, ec), end; !ec && it != end; it.increment(ec))
            if (sameNoCase(it->path().filename().string(), part.string())) {
                found = it->path();
                break;
            }
        if (found.empty()) return {};
        at = found;
    }
    return base.empty() ? at.lexically_relative(".") : at;
}

// `C:\…`, `C:/…` or `\\server\…`: absolute on the machine that wrote it, not on this one.
bool isForeignAbsolute(const std::string& name) {
    return (name.size() >= 2 && std::isalpha((unsigned char)name[0]) && name[1] == ':') || name.starts_with("//");
}

} // namespace

TextureFile findTextureFile(const std::string& folder, const std::string& written) {
    fs::path base(folder);
    fs::path asWritten = fs::path(written).is_absolute() ? fs::path(written) : base / written;
    if (isFile(asWritten)) return {asWritten.string(), ""};
    std::string slashed = written;
    std::replace(slashed.begin(), slashed.end(), '\\', '/');
    // A foreign absolute path loses its drive (or server): its folders may still be below ours.
    fs::path name(slashed);
    if (isForeignAbsolute(slashed)) {
        std::size_t from = slashed[1] == ':' ? 2 : std::min(slashed.find_first_not_of('/', 2), slashed.size());
        name = fs::path(slashed.substr(from)).relative_path();
    }
    fs::path candidate = name.is_absolute() ? name : base / name;
    if (isFile(candidate)) return {candidate.string(), ("found as '" + candidate.string() + "'")};
    if (!name.is_absolute())
        if (fs::path m = matchNoCase(base, name); !m.empty() && isFile(m))
            return {m.string(), ("found as '" + m.string() + "' (letter case differs)")};
    fs::path leaf = name.filename();
    if (leaf.empty()) return {};
    if (isFile(base / leaf)) return {(base / leaf).string(), ("found as '" + (base / leaf).string() + "'")};
    if (fs::path m = matchNoCase(base, leaf); !m.empty() && isFile(m))
        return {m.string(), ("found as '" + m.string() + "' (letter case differs)")};
    return {};
}

} // namespace phong::obj
