// Asset cache: consumes mesh specs (`builtin:NAME`, a mesh file), texture paths and scene file
// paths; produces each one loaded at most once, shared by every scene that names it. A batch
// worker keeps one for its whole life, so a 1,000-job run over one mesh reads it once; a
// scene file read alone uses a cache of its own (one load per distinct name in the file).
//
// A cache made with `validateOnly` reads no file: meshes are empty and textures absent (a
// built-in's name is checked), so that a scene or a batch job can be checked for every error
// of its own text (keys, types, values) before any asset file is opened.
#pragma once

#include "scene/assets.hpp"

#include <phong/texture.hpp>

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace phong {

struct SceneFile;

class AssetCache {
  public:
    enum class Mode { Load, ValidateOnly };
    explicit AssetCache(LoadOptions options = {}, Mode mode = Mode::Load);
    ~AssetCache();
    AssetCache(const AssetCache&) = delete;
    AssetCache& operator=(const AssetCache&) = delete;

    bool validateOnly() const { return mode_ == Mode::ValidateOnly; }

    // Each throws the load's phong::Error, the same one every time it is asked for again (a
    // broken file is read once, too). Safe to call from several threads at once: a name is
    // loaded by the first caller while the others wait for it.
    const LoadedAsset& mesh(const std::string& spec);
    std::shared_ptr<const Texture> texture(const std::string& path);
    const SceneFile& sceneFile(const std::string& path); // its meshes through this cache

    // How many loads were actually done (hits excluded): what the tests check.
    std::size_t loads() const;

  private:
    struct Entry;
    Entry& entry(const std::string& key);

    LoadOptions options_;
    Mode mode_;
    mutable std::mutex mutex_;
    std::map<std::string, std::unique_ptr<Entry>> entries_; // "mesh:", "texture:", "scene:" + name
    std::size_t loads_ = 0;
};

} // namespace phong
