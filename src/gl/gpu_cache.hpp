// GPU copies of scene resources kept across frames: consumes shared_ptr<const Mesh> or
// <const Texture>; produces the uploaded object, made once while the resource lives. An entry
// is keyed by address and remembers its owner weakly, so a new resource that reuses a freed
// address is uploaded afresh rather than mistaken for the old one.
#pragma once

#include <memory>
#include <unordered_map>
#include <utility>

namespace phong::gl {

template <class Resource, class Gpu> class GpuCache {
  public:
    // The GPU copy of `resource`, made with upload(const Resource&) when absent or stale.
    template <class Upload> Gpu& get(const std::shared_ptr<const Resource>& resource, Upload&& upload) {
        auto it = entries_.find(resource.get());
        if (it != entries_.end() && !it->second.owner.expired()) return it->second.gpu;
        Entry fresh{resource, upload(*resource)};
        if (it != entries_.end()) {
            it->second = std::move(fresh);
            return it->second.gpu;
        }
        return entries_.emplace(resource.get(), std::move(fresh)).first->second.gpu;
    }

    // Drops the copies of resources that no longer exist (their GL objects are deleted, so
    // the context must be current).
    void evictExpired() {
        std::erase_if(entries_, [](const auto& entry) { return entry.second.owner.expired(); });
    }

    std::size_t size() const { return entries_.size(); }

  private:
    struct Entry {
        std::weak_ptr<const Resource> owner;
        Gpu gpu;
    };
    std::unordered_map<const Resource*, Entry> entries_;
};

} // namespace phong::gl
