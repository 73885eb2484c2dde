// Files named by an asset, sandboxed to its folder (see asset_files.hpp).
//
// Why a sandbox: a downloaded .gltf may name `../../.ssh/id_rsa` or `/etc/shadow` as a
// "buffer"; phong would then read it, and a render could show its bytes. So by default a
// path must stay inside the asset's folder after `..` and symlinks are resolved.

#include "scene/asset_files.hpp"

#include "scene/obj_parse.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace phong {
namespace {

namespace fs = std::filesystem;

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// %XX → the byte; false on a malformed escape.
bool percentDecode(const std::string& text, std::string& out) {
    out.clear();
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') {
            out += text[i];
            continue;
        }
        if (i + 2 >= text.size()) return false;
        int hi = hexDigit(text[i + 1]), lo = hexDigit(text[i + 2]);
        if (hi < 0 || lo < 0) return false;
        out += char(hi * 16 + lo);
        i += 2;
    }
    return true;
}

// "scheme:" at the start (RFC 3986: a letter, then letters, digits, + - .).
bool hasScheme(const std::string& uri) {
    std::size_t colon = uri.find(':');
    if (colon == std::string::npos || colon == 0 || !std::isalpha((unsigned char)uri[0])) return false;
    return std::all_of(uri.begin(), uri.begin() + std::ptrdiff_t(colon),
                       [](char c) { return std::isalnum((unsigned char)c) || c == '+' || c == '-' || c == '.'; });
}

bool isInside(const fs::path& inner, const fs::path& outer) {
    auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
    return o == outer.end() || (std::next(o) == outer.end() && o->empty()); // "dir/" ends in an empty part
}

} // namespace

bool decodeBase64(const std::string& text, Bytes& out) {
    out.clear();
    std::size_t end = text.size();
    while (end > 0 && text[end - 1] == '=' && text.size() - end < 2) --end;
    if (end % 4 == 1) return false;
    out.reserve(end / 4 * 3 + 2);
    unsigned bits = 0;
    int count = 0;
    for (std::size_t i = 0; i < end; ++i) {
        char c = text[i];
        int v = c >= 'A' && c <= 'Z'   ? c - 'A'
                : c >= 'a' && c <= 'z' ? c - 'a' + 26
                : c >= '0' && c <= '9' ? c - '0' + 52
                : c == '+'             ? 62
                : c == '/'             ? 63
                                       : -1;
        if (v < 0) return false;
        bits = (bits << 6) | unsigned(v);
        if (++count == 4) {
            out.push_back(std::uint8_t(bits >> 16));
            out.push_back(std::uint8_t(bits >> 8));
            out.push_back(std::uint8_t(bits));
            bits = 0;
            count = 0;
        }
    }
    if (count == 2) out.push_back(std::uint8_t(bits >> 4));
    if (count == 3) {
        out.push_back(std::uint8_t(bits >> 10));
        out.push_back(std::uint8_t(bits >> 2));
    }
    return true;
}

std::string resolveAssetPath(const AssetFolder& folder, const std::string& uri, const std::string& file,
                             const std::string& pointer) {
    auto fail = [&](const std::string& what) { return inputError(file, 0, pointer + ": " + what); };
    std::string decoded;
    if (!percentDecode(uri, decoded)) throw fail("bad percent-encoding in '" + uri + "'");
    if (decoded.empty()) throw fail("empty URI");
    if (decoded.find('\0') != std::string::npos) throw fail("URI contains a NUL byte");
    if (hasScheme(decoded)) throw fail("'" + uri + "': only data: URIs and relative paths are supported");
    fs::path relative(decoded);
    fs::path base = folder.folder.empty() ? fs::path(".") : fs::path(folder.folder);
    fs::path full = relative.is_absolute() ? relative : base / relative;
    if (folder.allowAnyPath) return full.string();
    if (relative.is_absolute())
        throw fail("'" + uri + "' is an absolute path (only paths inside the asset's folder are read; "
                   "--allow-any-path permits it)");
    std::error_code ec;
    fs::path canonicalBase = fs::weakly_canonical(fs::absolute(base, ec), ec);
    fs::path canonicalFull = ec ? fs::path() : fs::weakly_canonical(fs::absolute(full, ec), ec);
    if (ec || !isInside(canonicalFull, canonicalBase))
        throw fail("'" + uri + "' is outside the asset's folder (--allow-any-path permits it)");
    return full.string();
}

Bytes readAssetUri(const AssetFolder& folder, const std::string& uri, const std::string& file,
                   const std::string& pointer) {
    auto fail = [&](const std::string& what) { return inputError(file, 0, pointer + ": " + what); };
    Bytes bytes;
    if (uri.rfind("data:", 0) == 0) {
        std::size_t comma = uri.find(',');
        if (comma == std::string::npos) throw fail("data: URI without ','");
        std::string header = uri.substr(5, comma - 5), data = uri.substr(comma + 1);
        bool base64 = header.size() >= 7 && header.compare(header.size() - 7, 7, ";base64") == 0;
        if (base64) {
            if (!decodeBase64(data, bytes)) throw fail("data: URI has invalid base64");
        } else {
            std::string decoded;
            if (!percentDecode(data, decoded)) throw fail("data: URI has bad percent-encoding");
            bytes.assign(decoded.begin(), decoded.end());
        }
        return bytes;
    }
    std::string path = resolveAssetPath(folder, uri, file, pointer);
    std::string text, reason;
    if (!obj::readWholeFile(path, text, reason)) throw fail("cannot open '" + path + "': " + reason);
    return Bytes(text.begin(), text.end());
}

} // namespace phong
