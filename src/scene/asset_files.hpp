// The files an asset names (glTF buffers and images): `data:` URIs and relative paths,
// confined to the asset's folder. Consumes a URI as written in the asset; produces its bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace phong {

using Bytes = std::vector<std::uint8_t>;

struct AssetFolder {
    std::string folder;        // the asset's own folder ("" = the working directory)
    bool allowAnyPath = false; // off: absolute paths, `..` escapes and outward symlinks are errors
};

// The bytes `uri` names. `where` is the message prefix ("FILE: /buffers/0/uri").
// `data:[mediatype][;base64],DATA` is decoded (base64 strictly; plain data percent-decoded);
// anything else is a percent-encoded relative path (RFC 3986, as glTF writes it).
// Throws inputError (exit 3) saying what is wrong.
Bytes readAssetUri(const AssetFolder& folder, const std::string& uri, const std::string& file,
                   const std::string& pointer);

// The file `uri` names, checked against the folder (used by readAssetUri; an image reader
// wants the path). The URI must not be a data: URI.
std::string resolveAssetPath(const AssetFolder& folder, const std::string& uri, const std::string& file,
                             const std::string& pointer);

// Strict base64 (RFC 4648, `=` padding optional, no whitespace); false on any bad character.
bool decodeBase64(const std::string& text, Bytes& out);

} // namespace phong
