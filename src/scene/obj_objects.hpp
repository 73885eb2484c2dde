// The OBJ reader's objects. Consumes face corners in file order, as (v, vt, vn) index triples
// into the file's lists, and the material each face uses; produces one indexed Mesh per
// material, its vertices de-duplicated per (v, vt, vn) and numbered in order of first use.
#pragma once

#include <phong/mesh.hpp>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace phong::obj {

// Asks for 2 MB pages under a large array's capacity (THP in "madvise" mode): one page fault
// per 2 MB instead of per 4 KB, which in this VM cost more than the parsing. A hint only.
void hugePages(const void* data, std::size_t bytes);
template <typename T> void hugePages(const std::vector<T>& v) { hugePages(v.data(), v.capacity() * sizeof(T)); }

// Room for `extra` more, and for the rest of the file at this chunk's rate (+ 25 %): one
// reallocation per section of the file instead of a doubling's many copies of a growing array.
// Reserved memory that is never touched is not resident.
template <typename T> void reserveAhead(std::vector<T>& v, std::size_t extra, double chunksLeft) {
    if (v.size() + extra <= v.capacity()) return;
    v.reserve(v.size() + extra + std::size_t(1.25 * double(extra) * chunksLeft));
    hugePages(v);
}

// One corner of a face: 0-based indices into the file's v, vt and vn lists; −1 = absent.
struct Corner {
    int v = -1, vt = -1, vn = -1;
    bool operator==(const Corner&) const = default;
};

struct CornerHash {
    std::size_t operator()(const Corner& c) const {
        return (std::size_t(unsigned(c.v)) * 73856093u) ^ (std::size_t(unsigned(c.vt)) * 19349663u) ^
               (std::size_t(unsigned(c.vn)) * 83492791u);
    }
};

// The triangles of one material, and the corner each of its vertices was made from.
struct ObjectBuilder {
    std::string materialName; // empty: the default material
    int usemtlLine = 0;       // where materialName was first used, for the warning if no library has it
    Mesh mesh;                // indices while reading; ObjectSet::finish fills the vertex arrays
    std::unordered_map<Corner, std::uint32_t, CornerHash> seamVertexOf; // vertices not in ObjectSet::firstOf_
    std::vector<Corner> cornerOf;                                       // per mesh vertex
};

class ObjectSet {
  public:
    std::vector<ObjectBuilder>& objects() { return objects_; }

    // The object of `material` (made by its first face; `usemtlLine` names it in warnings).
    ObjectBuilder& of(const std::string& material, int usemtlLine);

    // The mesh vertex of corner `c` of `object` (made on its first use); `positions` is the
    // count of v read so far.
    std::uint32_t vertex(ObjectBuilder& object, const Corner& c, std::size_t positions) {
        if (std::size_t(c.v) >= firstOf_.size()) growFirstOf(positions);
        First& first = firstOf_[std::size_t(c.v)];
        if (first.object == std::uint32_t(&object - objects_.data()) && object.cornerOf[first.vertex] == c)
            return first.vertex; // the common case, inline: a corner met before
        return firstOrSeam(object, c, first);
    }

    // Every object's vertex arrays from the file's lists, each list freed once used (so that
    // the peak stays near the meshes' own size), then smooth normals where a vertex has no vn.
    // `colours` is empty (no v had one) or per position up to the last coloured v: the rest
    // are white.
    void finish(std::vector<glm::vec3>& positions, std::vector<glm::vec3>& colours, std::vector<glm::vec2>& uvs,
                std::vector<glm::vec3>& normals);

  private:
    std::vector<ObjectBuilder> objects_;
    // Per OBJ position: the first mesh vertex made from it, and in which object. One table for
    // the file (not one per object: a file of many materials would multiply it). Only a
    // position with several (vt, vn) pairs (a uv or normal seam) goes on to a hash map.
    struct First {
        static constexpr std::uint32_t kNone = ~0u;
        std::uint32_t object = kNone, vertex = 0;
    };
    std::vector<First> firstOf_;
    std::uint32_t firstOrSeam(ObjectBuilder& object, const Corner& c, First& first);
    void growFirstOf(std::size_t positions);
};

} // namespace phong::obj
