// glTF 2.0 container: Consumes a .gltf (JSON) or .glb (binary: header, JSON chunk, BIN chunk)
// file; produces the parsed JSON, checked for version and required extensions, and the
// bytes of its buffers on demand. Everything after this reads through GltfDocument.
#pragma once

#include "scene/asset_files.hpp"
#include "scene/json_value.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace phong::gltf {

// The extensions a file may list in extensionsRequired.
inline constexpr const char* kSupportedExtensions[] = {"KHR_lights_punctual", "KHR_materials_emissive_strength"};

class GltfDocument {
  public:
    GltfDocument(const std::string& path, bool allowAnyPath);

    const std::string& path() const { return path_; }
    json::Value root() const { return json::Value(path_, json_); }
    const AssetFolder& folder() const { return folder_; }
    // `root()[name]` as an array, or an empty array when the key is absent.
    std::size_t count(const char* name) const;
    json::Value item(const char* name, std::size_t i) const { return root().get(name)[i]; }

    // The bytes of buffer `i`, exactly byteLength of them (read once, then kept).
    const Bytes& buffer(std::size_t i);

    Error error(const std::string& what) const { return inputError(path_, 0, what); }

  private:
    void readGlb(const Bytes& file);
    void checkAsset() const;

    std::string path_;
    AssetFolder folder_;
    nlohmann::json json_;
    std::optional<Bytes> bin_; // the GLB's BIN chunk
    std::vector<std::optional<Bytes>> buffers_;
};

} // namespace phong::gltf
