// The asset cache (see asset_cache.hpp): one entry per name, filled once under its own flag
// so that a slow load of one mesh never holds up the threads that want another, and a list of
// the names from the most to the least recently used, trimmed from its end past the budget.
#include "scene/asset_cache.hpp"

#include "image/png.hpp"
#include "scene/scene_file.hpp"

#include <exception>
#include <set>

namespace phong {

namespace {

// What an entry costs beyond its asset (the map node, the name, a failure's message): so that
// entries holding nothing (failed loads, a validating cache's names) are bounded too.
constexpr std::size_t kEntryOverhead = 256;

template <class T> std::size_t arrayBytes(const std::vector<T>& v) { return v.capacity() * sizeof(T); }

std::size_t objectsBytes(const std::vector<Object>& objects) {
    std::set<const void*> seen; // meshes and textures shared by several objects count once
    std::size_t n = 0;
    auto texture = [&](const std::shared_ptr<const Texture>& t) {
        if (t && seen.insert(t.get()).second) n += textureBytes(*t);
    };
    for (const Object& o : objects) {
        if (o.mesh && seen.insert(o.mesh.get()).second)
            n += arrayBytes(o.mesh->positions) + arrayBytes(o.mesh->normals) + arrayBytes(o.mesh->uvs) +
                 arrayBytes(o.mesh->colours) + arrayBytes(o.mesh->indices);
        texture(o.material.diffuseMap), texture(o.material.specularMap), texture(o.material.emissiveMap);
    }
    return n;
}

} // namespace

std::size_t textureBytes(const Texture& texture) {
    std::size_t n = 0;
    for (const Image& level : texture.levels) n += level.pixels.capacity();
    return n;
}

std::size_t assetBytes(const LoadedAsset& asset) { return objectsBytes(asset.objects); }

struct AssetCache::Entry {
    std::once_flag once;
    std::exception_ptr error; // the load's failure, thrown again to every later caller
    std::shared_ptr<const LoadedAsset> mesh;
    std::shared_ptr<const Texture> texture;
    std::shared_ptr<const SceneFile> scene;
    Lru::iterator position; // in lru_, while cached
    bool cached = true;     // false once evicted (a load in flight then counts nothing)
    std::size_t bytes = 0;  // counted in bytes_ once loaded
};

AssetCache::AssetCache(LoadOptions options, Mode mode, std::size_t budget)
    : options_(options), mode_(mode), budget_(budget) {}
AssetCache::~AssetCache() = default;

std::shared_ptr<AssetCache::Entry> AssetCache::entry(const std::string& key) {
    std::lock_guard lock(mutex_);
    std::shared_ptr<Entry>& e = entries_[key];
    if (!e) {
        e = std::make_shared<Entry>();
        lru_.push_front(key);
        e->position = lru_.begin();
    } else {
        lru_.splice(lru_.begin(), lru_, e->position);
    }
    return e; // the caller's share keeps it alive if it is evicted meanwhile
}

void AssetCache::fillOnce(Entry& e, const std::function<std::size_t()>& load) {
    std::call_once(e.once, [&] {
        std::size_t bytes = kEntryOverhead;
        bool done = false;
        try {
            bytes += load();
            done = true;
        } catch (...) {
            e.error = std::current_exception();
        }
        std::lock_guard lock(mutex_);
        loads_ += done && !validateOnly() ? 1 : 0;
        if (!e.cached) return;
        e.bytes = bytes;
        bytes_ += bytes;
        evictPastBudget();
    });
    if (e.error) std::rethrow_exception(e.error);
}

void AssetCache::evictPastBudget() {
    while (bytes_ > budget_ && !lru_.empty()) {
        auto it = entries_.find(lru_.back());
        Entry& e = *it->second;
        bytes_ -= e.bytes; // 0 for an entry still loading: its loader counts nothing then
        e.cached = false;
        lru_.pop_back();
        entries_.erase(it);
        ++evictions_;
    }
    peak_ = std::max(peak_, bytes_);
}

std::shared_ptr<const LoadedAsset> AssetCache::mesh(const std::string& spec) {
    std::shared_ptr<Entry> e = entry("mesh:" + spec);
    fillOnce(*e, [&]() -> std::size_t {
        // A built-in's name and level are part of the text being checked: made once and
        // dropped (no file is read). A file is left for the run.
        if (validateOnly()) {
            if (spec.rfind("builtin:", 0) == 0) loadAsset(spec, options_);
            e->mesh = std::make_shared<const LoadedAsset>();
            return 0;
        }
        auto asset = std::make_shared<const LoadedAsset>(loadAsset(spec, options_));
        e->mesh = asset;
        return assetBytes(*asset);
    });
    return e->mesh;
}

std::shared_ptr<const Texture> AssetCache::texture(const std::string& path) {
    std::shared_ptr<Entry> e = entry("texture:" + path);
    fillOnce(*e, [&]() -> std::size_t {
        if (validateOnly()) return 0;
        auto texture = std::make_shared<const Texture>(Texture::fromImage(readImage(path), path));
        e->texture = texture;
        return textureBytes(*texture);
    });
    return e->texture;
}

std::shared_ptr<const SceneFile> AssetCache::sceneFile(const std::string& path) {
    std::shared_ptr<Entry> e = entry("scene:" + path);
    fillOnce(*e, [&]() -> std::size_t {
        auto file = std::make_shared<const SceneFile>(readSceneFile(path, *this));
        e->scene = file;
        // Its meshes are also entries of their own; counted here too, so that what the scene
        // keeps alive after they are evicted is bounded (an overcount, never an undercount).
        return objectsBytes(file->scene.objects);
    });
    return e->scene;
}

void AssetCache::setBudget(std::size_t bytes) {
    std::lock_guard lock(mutex_);
    budget_ = bytes;
    evictPastBudget();
}

std::size_t AssetCache::counter(const std::size_t& field) const {
    std::lock_guard lock(mutex_);
    return field;
}

std::size_t AssetCache::budget() const { return counter(budget_); }
std::size_t AssetCache::bytes() const { return counter(bytes_); }
std::size_t AssetCache::peakBytes() const { return counter(peak_); }
std::size_t AssetCache::loads() const { return counter(loads_); }
std::size_t AssetCache::evictions() const { return counter(evictions_); }

} // namespace phong
