// Asset cache: consumes mesh specs (`builtin:NAME`, a mesh file), texture paths and scene file
// paths; produces each one loaded at most once while it stays cached, shared by every scene
// that names it. A batch worker keeps one for its whole life, so a 1,000-job run over one mesh
// reads it once; a scene file read alone uses a cache of its own (one load per distinct name).
//
// The cache is bounded by bytes (the meshes' arrays and the textures' mip chains it holds):
// past the bound, the least recently used entries are dropped (a later job reads them again).
// What a caller got stays alive as long as it holds it (shared pointers), so a job in flight
// never loses its mesh; memory is the bound plus what the jobs in flight hold.
//
// A cache made with `validateOnly` reads no file: meshes are empty and textures absent (a
// built-in's name is checked), so that a scene or a batch job can be checked for every error
// of its own text (keys, types, values) before any asset file is opened.
#pragma once

#include "scene/assets.hpp"

#include <phong/texture.hpp>

#include <cstddef>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace phong {

struct SceneFile;

// What a loaded asset holds in memory: its meshes' arrays and its textures' mip chains, each
// counted once however many objects share it.
std::size_t assetBytes(const LoadedAsset& asset);
std::size_t textureBytes(const Texture& texture);

class AssetCache {
  public:
    enum class Mode { Load, ValidateOnly };
    static constexpr std::size_t kDefaultBudget = std::size_t(1) << 30; // 1 GiB (`phong batch --cache-mb`)
    explicit AssetCache(LoadOptions options = {}, Mode mode = Mode::Load, std::size_t budget = kDefaultBudget);
    ~AssetCache();
    AssetCache(const AssetCache&) = delete;
    AssetCache& operator=(const AssetCache&) = delete;

    bool validateOnly() const { return mode_ == Mode::ValidateOnly; }

    // Each throws the load's phong::Error, the same one every time it is asked for again while
    // the entry stays cached (a broken file is read once, too). Safe to call from several
    // threads at once: a name is loaded by the first caller while the others wait for it.
    std::shared_ptr<const LoadedAsset> mesh(const std::string& spec);
    std::shared_ptr<const Texture> texture(const std::string& path);
    std::shared_ptr<const SceneFile> sceneFile(const std::string& path); // its meshes through this cache

    // The bound in bytes; a smaller one evicts at once. 0: nothing stays cached.
    void setBudget(std::size_t bytes);
    std::size_t budget() const;
    // Bytes held by the cached entries now, and the most they ever held (what the tests check).
    std::size_t bytes() const;
    std::size_t peakBytes() const;
    // How many loads were actually done (hits excluded), and how many entries were evicted.
    std::size_t loads() const;
    std::size_t evictions() const;

  private:
    struct Entry;
    using Lru = std::list<std::string>;                   // most recently used first
    std::shared_ptr<Entry> entry(const std::string& key); // found or made, and now the most recent
    // Runs `load` (returning the bytes it holds) once for `e`; a failure is kept and rethrown.
    void fillOnce(Entry& e, const std::function<std::size_t()>& load);
    void evictPastBudget();                              // with mutex_ held
    std::size_t counter(const std::size_t& field) const; // read under mutex_

    LoadOptions options_;
    Mode mode_;
    mutable std::mutex mutex_;
    std::map<std::string, std::shared_ptr<Entry>> entries_; // "mesh:", "texture:", "scene:" + name
    Lru lru_;
    std::size_t budget_, bytes_ = 0, peak_ = 0, loads_ = 0, evictions_ = 0;
};

} // namespace phong
