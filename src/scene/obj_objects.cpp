// The OBJ reader's objects (see obj_objects.hpp): vertex numbering while the file is read, the
// vertex arrays and the smooth normals once it has been.

#include "scene/obj_objects.hpp"

#include <algorithm>
#include <cstdint>
#include <sys/mman.h>

namespace phong::obj {
namespace {

// The area-weighted smooth normal of computeSmoothNormals over *all* the object's triangles
// around its OBJ position index, for each vertex without a usable vn (its normal is zero).
// Welding by position index, not by (v, vt), keeps uv seams from showing as normal seams.
void smoothMissingNormals(ObjectBuilder& object, std::size_t positionCount) {
    Mesh& mesh = object.mesh;
    std::vector<bool> needsNormal(mesh.normals.size());
    for (std::size_t i = 0; i < mesh.normals.size(); ++i) needsNormal[i] = mesh.normals[i] == glm::vec3(0.0f);
    if (std::find(needsNormal.begin(), needsNormal.end(), true) == needsNormal.end()) return;
    // A mesh of the object's OBJ positions (each once, in order of first use) and its triangles.
    constexpr std::uint32_t kNone = ~0u;
    Mesh welded;
    std::vector<std::uint32_t> weldedOf(positionCount, kNone); // per OBJ position
    for (std::size_t i = 0; i < object.cornerOf.size(); ++i) {
        std::uint32_t& w = weldedOf[std::size_t(object.cornerOf[i].v)];
        if (w == kNone) w = std::uint32_t(welded.positions.size()), welded.positions.push_back(mesh.positions[i]);
    }
    auto weldedIndex = [&](std::uint32_t i) { return weldedOf[std::size_t(object.cornerOf[i].v)]; };
    welded.indices.reserve(mesh.indices.size());
    for (std::uint32_t i : mesh.indices) welded.indices.push_back(weldedIndex(i));
    computeSmoothNormals(welded);
    for (std::size_t i = 0; i < mesh.normals.size(); ++i)
        if (needsNormal[i]) mesh.normals[i] = welded.normals[weldedIndex(std::uint32_t(i))];
}

template <typename T> void freeVector(T& v) { T().swap(v); } // clear() keeps the memory

// One vertex array of every object from one of the file's lists (by each vertex's corner;
// absent → zero), then the list freed: one array at a time keeps the peak low.
template <typename T>
void gather(std::vector<ObjectBuilder>& objects, std::vector<T> Mesh::*array, int Corner::*index,
            std::vector<T>& list) {
    for (ObjectBuilder& o : objects) {
        std::vector<T>& out = o.mesh.*array;
        out.reserve(o.cornerOf.size());
        hugePages(out);
        out.resize(o.cornerOf.size());
        for (std::size_t i = 0; i < o.cornerOf.size(); ++i) {
            int k = o.cornerOf[i].*index;
            out[i] = k >= 0 ? list[std::size_t(k)] : T(0.0f);
        }
    }
    freeVector(list);
}

} // namespace

void hugePages(const void* data, std::size_t bytes) {
    constexpr std::uintptr_t k2M = std::uintptr_t(2) << 20;
    std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + k2M - 1) & ~(k2M - 1);
    std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(k2M - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

ObjectBuilder& ObjectSet::of(const std::string& material, int usemtlLine) {
    auto it = std::find_if(objects_.begin(), objects_.end(),
                           [&](const ObjectBuilder& o) { return o.materialName == material; });
    return it != objects_.end() ? *it : objects_.emplace_back(ObjectBuilder{material, usemtlLine, {}, {}, {}});
}

std::uint32_t ObjectSet::firstOrSeam(ObjectBuilder& object, const Corner& c, First& first) {
    std::uint32_t next = std::uint32_t(object.cornerOf.size());
    if (first.object == First::kNone) {
        first = {std::uint32_t(&object - objects_.data()), next};
    } else {
        auto [it, added] = object.seamVertexOf.try_emplace(c, next);
        if (!added) return it->second;
    }
    object.cornerOf.push_back(c);
    return next;
}

void ObjectSet::growFirstOf(std::size_t positions) {
    if (positions > firstOf_.capacity()) { // 2 MB pages for the table (a fault per 4 KB page cost more than filling it)
        firstOf_.reserve(std::max(positions, 2 * firstOf_.capacity()));
        hugePages(firstOf_);
    }
    firstOf_.resize(positions, First{});
}

void ObjectSet::finish(std::vector<glm::vec3>& positions, std::vector<glm::vec3>& colours, std::vector<glm::vec2>& uvs,
                       std::vector<glm::vec3>& normals) {
    freeVector(firstOf_);
    std::size_t positionCount = positions.size();
    for (ObjectBuilder& o : objects_) freeVector(o.seamVertexOf);
    if (!colours.empty()) {
        colours.resize(positionCount, glm::vec3(1.0f));
        gather(objects_, &Mesh::colours, &Corner::v, colours);
    }
    gather(objects_, &Mesh::positions, &Corner::v, positions);
    gather(objects_, &Mesh::uvs, &Corner::vt, uvs);
    gather(objects_, &Mesh::normals, &Corner::vn, normals); // unit or zero: zero = no usable vn
    for (ObjectBuilder& o : objects_) {
        smoothMissingNormals(o, positionCount);
        freeVector(o.cornerOf);
    }
}

} // namespace phong::obj
