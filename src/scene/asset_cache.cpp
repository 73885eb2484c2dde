// The asset cache (see asset_cache.hpp): one entry per name, filled once under its own flag
// so that a slow load of one mesh never holds up the threads that want another.
#include "scene/asset_cache.hpp"

#include "image/png.hpp"
#include "scene/scene_file.hpp"

#include <exception>
#include <functional>

namespace phong {

struct AssetCache::Entry {
    std::once_flag once;
    std::exception_ptr error; // the load's failure, thrown again to every later caller
    LoadedAsset mesh;
    std::shared_ptr<const Texture> texture;
    std::unique_ptr<SceneFile> scene;
};

AssetCache::AssetCache(LoadOptions options, Mode mode) : options_(options), mode_(mode) {}
AssetCache::~AssetCache() = default;

AssetCache::Entry& AssetCache::entry(const std::string& key) {
    std::lock_guard lock(mutex_);
    std::unique_ptr<Entry>& e = entries_[key];
    if (!e) e = std::make_unique<Entry>();
    return *e; // entries are never removed: the reference stays valid
}

namespace {

// Runs `load` once for `e`; a failure is kept and rethrown on every call.
template <class E> void fillOnce(E& e, const std::function<void()>& load) {
    std::call_once(e.once, [&] {
        try {
            load();
        } catch (...) {
            e.error = std::current_exception();
        }
    });
    if (e.error) std::rethrow_exception(e.error);
}

} // namespace

const LoadedAsset& AssetCache::mesh(const std::string& spec) {
    Entry& e = entry("mesh:" + spec);
    fillOnce(e, [&] {
        // A built-in's name and level are part of the text being checked: made once and
        // dropped (no file is read). A file is left for the run.
        if (validateOnly()) {
            if (spec.rfind("builtin:", 0) == 0) loadAsset(spec, options_);
            return;
        }
        e.mesh = loadAsset(spec, options_);
        std::lock_guard lock(mutex_);
        ++loads_;
    });
    return e.mesh;
}

std::shared_ptr<const Texture> AssetCache::texture(const std::string& path) {
    Entry& e = entry("texture:" + path);
    fillOnce(e, [&] {
        if (validateOnly()) return;
        e.texture = std::make_shared<const Texture>(Texture::fromImage(readImage(path), path));
        std::lock_guard lock(mutex_);
        ++loads_;
    });
    return e.texture;
}

const SceneFile& AssetCache::sceneFile(const std::string& path) {
    Entry& e = entry("scene:" + path);
    fillOnce(e, [&] {
        e.scene = std::make_unique<SceneFile>(readSceneFile(path, *this));
        std::lock_guard lock(mutex_);
        ++loads_;
    });
    return *e.scene;
}

std::size_t AssetCache::loads() const {
    std::lock_guard lock(mutex_);
    return loads_;
}

} // namespace phong
