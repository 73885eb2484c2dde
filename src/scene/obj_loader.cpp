// Wavefront OBJ → phong::Objects, our own strict reader (DESIGN.md §5 says why not a library).
//
// Consumes: an .obj file and the .mtl files and colour maps it names.
// Produces: one Object per material that faces actually use, in first-use order; faces
//           before any `usemtl` use the default Material (white md, no map).
//
// Decisions (each one an error message in obj_loader_test.cpp):
// - Statements: v (3 or 4 numbers, or 6: "x y z r g b", a vertex colour), vt (2 or 3),
//   vn (3), f, mtllib, usemtl. Accepted and ignored: g o s l p mg lod shadow_obj trace_obj
//   bevel c_interp d_interp (grouping, smoothing groups, points and lines have no bearing on
//   lit triangles). Free-form geometry (vp cstype curv surf … usemap) is skipped with one
//   warning per keyword; anything else is "unsupported statement".
// - Leniency (warnings, LoadOptions::strict makes them errors): a UTF-8 byte-order mark; a
//   missing mtllib; `usemtl` of a material no library defines (Blender's `usemtl None`) —
//   drawn with the default material. Materials are looked up when the file has been read,
//   so `usemtl` may come before its `mtllib`.
// - Faces: v, v/vt, v//vn, v/vt/vn (also v/vt/ with a warning), negative indices relative to
//   the elements read so far.
//   All vertices of one face use the same form: a face with uvs on some corners only has no
//   sensible texture mapping. Convex polygons become triangle fans (0, i, i+1), concave ones
//   are ear-clipped in their plane (polygon.hpp).
// - Vertices are de-duplicated per (v, vt, vn) triple, per object: a table indexed by the
//   position holds the first vertex made from it, and only a position with several (vt, vn)
//   pairs (a uv or normal seam) goes on to a hash map — no hash lookup per corner.
// - Normals: a vertex without vn (or whose vn is zero) gets the area-weighted smooth normal
//   of computeSmoothNormals over *all* the object's triangles around its OBJ position index.
//   Welding by position index, not by (v, vt), keeps uv seams from showing as normal seams;
//   vertices that have a vn keep it (normalized).
// - Missing vt → uv (0, 0). OBJ's v runs up from the image's bottom: stored as (u, 1 − v).
// - Vertex colours (`v x y z r g b`, r g b ≥ 0) multiply md. Once one v has a colour, a v
//   without one is white; a file without any gives meshes without colours. The colour belongs
//   to the position index, so it is part of the (v, vt, vn) identity of a vertex.
// - A material's map -s/-o (mtl_loader.hpp) are baked into its object's uvs, in OBJ's
//   convention (u·su + ou, v·sv + ov) before the flip: one Object per material makes that exact.
// - A file without faces is an error: there would be nothing to draw.

#include "scene/assets.hpp"
#include "scene/load_warnings.hpp"
#include "scene/mtl_loader.hpp"
#include "scene/obj_parse.hpp"
#include "scene/polygon.hpp"

#include <phong/limits.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string_view>
#include <unordered_map>

namespace phong {
namespace {

using obj::Statement;
using obj::StatementReader;

constexpr std::array<std::string_view, 12> kIgnored{"g",   "o",          "s",         "l",     "p",        "mg",
                                                    "lod", "shadow_obj", "trace_obj", "bevel", "c_interp", "d_interp"};
// Free-form curves and surfaces and the texture-map library of the OBJ spec: nothing to light.
constexpr std::array<std::string_view, 25> kFreeForm{
    "vp",  "cstype", "deg", "bmat", "step", "curv", "curv2", "surf",  "parm",  "trim",   "hole",   "scrv", "sp",
    "end", "con",    "bsp", "bzp",  "cdc",  "cdp",  "res",   "ctech", "stech", "usemap", "maplib", "csh"};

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

// "v", "v/vt", "v//vn" or "v/vt/vn", for messages.
std::string formOf(const Corner& c) { return c.vt < 0 ? (c.vn < 0 ? "v" : "v//vn") : (c.vn < 0 ? "v/vt" : "v/vt/vn"); }

// The triangles of one material, and what smoothing needs to know about their vertices.
struct ObjectBuilder {
    std::string materialName; // empty: the default material
    int usemtlLine = 0;       // where materialName was first used, for the warning if no library has it
    Mesh mesh;
    std::unordered_map<Corner, std::uint32_t, CornerHash> seamVertexOf; // vertices not in ObjReader::firstOf_
    std::vector<Corner> cornerOf;  // per mesh vertex: the (v, vt, vn) it was made from
    std::vector<int> positionOf;   // per mesh vertex: its OBJ position index
    std::vector<bool> needsNormal; // per mesh vertex: no usable vn
};

class ObjReader {
  public:
    ObjReader(const std::string& path, std::string_view text, LoadWarnings& warnings)
        : in_(path, text), warnings_(warnings) {}
    std::vector<Object> read();

  private:
    void statement(const Statement& s);
    void vertex(const Statement& s);
    void vertexColour(const Statement& s, glm::vec3 colour);
    void face(const Statement& s);
    void materialLibraries(const Statement& s);
    void useMaterial(const Statement& s);
    Corner corner(const Statement& s, std::string_view token);
    Material material(ObjectBuilder& object, obj::TextureCache& textures);
    int index(const Statement& s, std::string_view text, std::string_view token, std::size_t count,
              const char* what) const;
    std::uint32_t meshVertex(const Statement& s, ObjectBuilder& object, const Corner& c);
    static void smoothMissingNormals(ObjectBuilder& object);
    static void bakeUvTransform(Mesh& mesh, const obj::MtlEntry& entry);

    StatementReader in_;
    LoadWarnings& warnings_;
    std::vector<glm::vec3> positions_;
    std::vector<glm::vec3> colours_; // per position, once some v had a colour (white before it); else empty
    std::vector<glm::vec2> uvs_;
    std::vector<glm::vec3> normals_; // normalized; zero where the file's vn was zero
    obj::MaterialLibrary library_;
    std::vector<std::string> librariesRead_;
    std::vector<ObjectBuilder> objects_;
    std::string material_; // the current `usemtl`; empty = default
    int usemtlLine_ = 0;
    ObjectBuilder* object_ = nullptr; // material_'s builder; null after usemtl (so before any emplace_back)
    std::vector<float> numbers_;      // the current statement's, reused
    std::size_t triangles_ = 0;       // in all objects, against kMaxTriangles
    // Per OBJ position: the first mesh vertex made from it, and in which object. One table for
    // the file (not one per object: a file of many materials would multiply it).
    struct First {
        static constexpr std::uint32_t kNone = ~0u;
        std::uint32_t object = kNone, vertex = 0;
    };
    std::vector<First> firstOf_;
    std::vector<Corner> corners_;                            // the current face's corners
    std::vector<std::uint32_t> vertices_;                    // and mesh vertices
    std::vector<glm::vec3> polygon_;                         // and positions, for triangulate
    std::vector<std::array<std::uint32_t, 3>> triangles_of_; // its triangles, as corner numbers
};

std::vector<Object> ObjReader::read() {
    if (in_.hadByteOrderMark()) warnings_.warn(in_.path(), 1, "BOM", "UTF-8 byte-order mark ignored");
    Statement s;
    while (in_.next(s)) statement(s);
    if (objects_.empty()) throw inputError(in_.path(), 0, "contains no faces");
    obj::TextureCache textures;
    std::vector<Object> result;
    for (ObjectBuilder& object : objects_) {
        smoothMissingNormals(object);
        if (!colours_.empty()) object.mesh.colours.resize(object.mesh.positions.size(), glm::vec3(1.0f));
        Object o;
        o.material = material(object, textures);
        object.mesh.name =
            object.materialName.empty() ? std::filesystem::path(in_.path()).stem().string() : object.materialName;
        o.mesh = std::make_shared<const Mesh>(std::move(object.mesh));
        result.push_back(std::move(o));
    }
    return result;
}

Material ObjReader::material(ObjectBuilder& object, obj::TextureCache& textures) {
    if (object.materialName.empty()) return Material{};
    auto it = library_.find(object.materialName);
    if (it == library_.end()) {
        warnings_.warn(in_.path(), object.usemtlLine, "unknown material",
                       "unknown material '" + object.materialName +
                           "' (in no mtllib); drawn with the default material");
        return Material{};
    }
    if (it->second.uvTransform) bakeUvTransform(object.mesh, it->second);
    return obj::resolveMaterial(it->second, textures, warnings_);
}

void ObjReader::statement(const Statement& s) {
    if (s.keyword == "v" || s.keyword == "vt" || s.keyword == "vn") return vertex(s);
    if (s.keyword == "f") return face(s);
    if (s.keyword == "mtllib") return materialLibraries(s);
    if (s.keyword == "usemtl") return useMaterial(s);
    for (std::string_view k : kIgnored)
        if (s.keyword == k) return;
    for (std::string_view k : kFreeForm)
        if (s.keyword == k)
            return warnings_.warn(in_.path(), s.line, "free-form " + std::string(k),
                                  "free-form statement '" + std::string(k) + "' skipped (only polygons are drawn)");
    throw in_.error(s, "unsupported statement '" + std::string(s.keyword) + "'");
}

void ObjReader::vertex(const Statement& s) {
    std::size_t n = s.args.size();
    numbers_.clear();
    for (std::string_view token : s.args) numbers_.push_back(in_.number(s, token)); // each checked, used or not
    const std::vector<float>& x = numbers_;
    if (positions_.size() + uvs_.size() + normals_.size() >= kMaxVertices)
        throw in_.error(s, "more than the limit of " + std::to_string(kMaxVertices) +
                               " v, vt and vn statements (kMaxVertices)");
    if (s.keyword == "v") {
        if (n != 3 && n != 4 && n != 6)
            throw in_.error(s, "'v' needs 3 or 4 numbers (6 with a vertex colour), got " + std::to_string(n));
        positions_.push_back({x[0], x[1], x[2]});
        if (n == 6 || !colours_.empty()) vertexColour(s, n == 6 ? glm::vec3(x[3], x[4], x[5]) : glm::vec3(1.0f));
    } else if (s.keyword == "vt") {
        if (n != 2 && n != 3) throw in_.error(s, "'vt' needs 2 or 3 numbers, got " + std::to_string(n));
        uvs_.push_back({x[0], 1.0f - x[1]});
    } else {
        if (n != 3) throw in_.error(s, "'vn' needs 3 numbers, got " + std::to_string(n));
        glm::vec3 normal{x[0], x[1], x[2]};
        float length = glm::length(normal);
        normals_.push_back(length > 0.0f ? normal / length : glm::vec3(0.0f));
    }
}

void ObjReader::vertexColour(const Statement& s, glm::vec3 colour) {
    if (colour.r < 0.0f || colour.g < 0.0f || colour.b < 0.0f)
        throw in_.error(s, "a vertex colour must be ≥ 0 (r g b after x y z)");
    colours_.resize(positions_.size() - 1, glm::vec3(1.0f)); // the positions before the first colour
    colours_.push_back(colour);
}

int ObjReader::index(const Statement& s, std::string_view text, std::string_view token, std::size_t count,
                     const char* what) const {
    long long i = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), i);
    if (ec != std::errc() || end != text.data() + text.size())
        throw in_.error(s, "bad index '" + std::string(text) + "' in face vertex '" + std::string(token) + "'");
    if (i == 0) throw in_.error(s, "index 0 in face vertex '" + std::string(token) + "' (OBJ indices start at 1)");
    long long resolved = i > 0 ? i - 1 : (long long)count + i;
    if (resolved < 0 || resolved >= (long long)count)
        throw in_.error(s, std::string(what) + " index " + std::to_string(i) + " out of range (" +
                               std::to_string(count) + " defined so far)");
    return int(resolved);
}

Corner ObjReader::corner(const Statement& s, std::string_view token) {
    std::size_t slash1 = token.find('/');
    std::size_t slash2 = slash1 == std::string_view::npos ? slash1 : token.find('/', slash1 + 1);
    bool tooMany = slash2 != std::string_view::npos && token.find('/', slash2 + 1) != std::string_view::npos;
    std::string_view v = token.substr(0, slash1);
    std::string_view vt = slash1 == std::string_view::npos ? "" : token.substr(slash1 + 1, slash2 - slash1 - 1);
    std::string_view vn = slash2 == std::string_view::npos ? "" : token.substr(slash2 + 1);
    bool vtMissing = slash1 != std::string_view::npos && slash2 == std::string_view::npos && vt.empty(); // "1/"
    bool vnMissing = slash2 != std::string_view::npos && vn.empty(); // "1//", "1/2/"
    if (vnMissing && !vt.empty() && !tooMany && !v.empty()) {        // "1/2/": some exporters end every corner so
        warnings_.warn(in_.path(), s.line, "trailing slash",
                       "face vertex '" + std::string(token) + "' read as v/vt (a trailing '/')");
        vnMissing = false;
    }
    if (tooMany || v.empty() || vtMissing || vnMissing)
        throw in_.error(s, "bad face vertex '" + std::string(token) + "' (accepted: v, v/vt, v//vn, v/vt/vn)");
    Corner c;
    c.v = index(s, v, token, positions_.size(), "position");
    if (!vt.empty()) c.vt = index(s, vt, token, uvs_.size(), "texture coordinate");
    if (!vn.empty()) c.vn = index(s, vn, token, normals_.size(), "normal");
    return c;
}

std::uint32_t ObjReader::meshVertex(const Statement& s, ObjectBuilder& object, const Corner& c) {
    if (std::size_t(c.v) >= firstOf_.size()) firstOf_.resize(positions_.size(), First{});
    First& first = firstOf_[std::size_t(c.v)];
    std::uint32_t objectIndex = std::uint32_t(&object - objects_.data());
    std::uint32_t next = std::uint32_t(object.mesh.positions.size());
    if (first.object == First::kNone) {
        first = {objectIndex, next};
    } else {
        if (first.object == objectIndex && object.cornerOf[first.vertex] == c) return first.vertex;
        auto [it, added] = object.seamVertexOf.try_emplace(c, next);
        if (!added) return it->second;
    }
    if (object.mesh.positions.size() >= std::numeric_limits<std::uint32_t>::max())
        throw in_.error(s, "more vertices than 32-bit indices can address");
    bool hasNormal = c.vn >= 0 && normals_[std::size_t(c.vn)] != glm::vec3(0.0f);
    object.mesh.positions.push_back(positions_[std::size_t(c.v)]);
    if (!colours_.empty()) { // white for the vertices this object made before the first colour
        object.mesh.colours.resize(object.mesh.positions.size() - 1, glm::vec3(1.0f));
        object.mesh.colours.push_back(colours_[std::size_t(c.v)]);
    }
    object.mesh.uvs.push_back(c.vt >= 0 ? uvs_[std::size_t(c.vt)] : glm::vec2(0.0f));
    object.mesh.normals.push_back(hasNormal ? normals_[std::size_t(c.vn)] : glm::vec3(0.0f));
    object.positionOf.push_back(c.v);
    object.cornerOf.push_back(c);
    object.needsNormal.push_back(!hasNormal);
    return next;
}

void ObjReader::face(const Statement& s) {
    if (s.args.size() < 3) throw in_.error(s, "'f' needs at least 3 vertices, got " + std::to_string(s.args.size()));
    std::vector<Corner>& corners = corners_;
    corners.clear();
    for (std::string_view token : s.args) {
        corners.push_back(corner(s, token));
        if ((corners.back().vt < 0) != (corners.front().vt < 0) || (corners.back().vn < 0) != (corners.front().vn < 0))
            throw in_.error(s, "face mixes vertex forms '" + formOf(corners.front()) + "' and '" +
                                   formOf(corners.back()) + "'");
    }
    if (!object_) {
        auto it = std::find_if(objects_.begin(), objects_.end(),
                               [&](const ObjectBuilder& o) { return o.materialName == material_; });
        object_ = it != objects_.end() ? &*it : &objects_.emplace_back(ObjectBuilder{material_, usemtlLine_});
    }
    ObjectBuilder& object = *object_;
    std::size_t triangles = corners.size() - 2;
    if ((triangles_ += triangles) > kMaxTriangles)
        throw in_.error(s, "more than the limit of " + std::to_string(kMaxTriangles) + " triangles (kMaxTriangles)");
    vertices_.clear();
    for (const Corner& c : corners) vertices_.push_back(meshVertex(s, object, c));
    if (corners.size() == 3) {
        object.mesh.indices.insert(object.mesh.indices.end(), vertices_.begin(), vertices_.end());
        return;
    }
    polygon_.clear();
    for (const Corner& c : corners) polygon_.push_back(positions_[std::size_t(c.v)]);
    triangles_of_.clear();
    if (!triangulate(polygon_, triangles_of_))
        warnings_.warn(in_.path(), s.line, "large concave polygon",
                       "concave polygon of " + std::to_string(corners.size()) + " corners (over " +
                           std::to_string(kMaxEarClippedCorners) + ") drawn as a fan");
    for (const auto& t : triangles_of_)
        for (std::uint32_t k : t) object.mesh.indices.push_back(vertices_[k]);
}

void ObjReader::materialLibraries(const Statement& s) {
    if (s.args.empty()) throw in_.error(s, "'mtllib' needs a file name");
    std::filesystem::path folder = std::filesystem::path(in_.path()).parent_path();
    // Several names, or one name with spaces in it (as some exporters write): the whole rest
    // of the line wins when it names a file.
    // (The error_code form: a name the file system refuses, e.g. over 255 bytes, would throw.)
    std::vector<std::string_view> names = s.args;
    std::error_code ec;
    if (names.size() > 1 && std::filesystem::is_regular_file(folder / s.rest, ec)) names = {s.rest};
    for (std::string_view name : names) {
        std::string path = (folder / name).string();
        if (std::find(librariesRead_.begin(), librariesRead_.end(), path) != librariesRead_.end()) continue;
        std::string text, reason;
        librariesRead_.push_back(path);
        bool missing =
            !std::filesystem::exists(path, ec); // a file that is there but unreadable or too big stays an error
        if (!obj::readWholeFile(path, text, reason) && !missing)
            throw in_.error(s, "cannot open material library '" + std::string(name) + "': " + reason);
        if (missing) {
            warnings_.warn(in_.path(), s.line, "missing mtllib",
                           "cannot open material library '" + std::string(name) + "': " + reason +
                               "; its materials are drawn with the default material");
            continue;
        }
        obj::parseMtl(path, std::move(text), library_, warnings_);
    }
}

void ObjReader::useMaterial(const Statement& s) {
    if (s.rest.empty()) throw in_.error(s, "'usemtl' needs a material name");
    material_ = std::string(s.rest);
    usemtlLine_ = s.line;
    object_ = nullptr;
}

void ObjReader::smoothMissingNormals(ObjectBuilder& object) {
    if (std::find(object.needsNormal.begin(), object.needsNormal.end(), true) == object.needsNormal.end()) return;
    // A mesh of the object's OBJ positions (each once) and its triangles, for computeSmoothNormals.
    Mesh welded;
    std::unordered_map<int, std::uint32_t> weldedIndex;
    for (std::size_t i = 0; i < object.positionOf.size(); ++i) {
        auto [it, added] = weldedIndex.try_emplace(object.positionOf[i], std::uint32_t(welded.positions.size()));
        if (added) welded.positions.push_back(object.mesh.positions[i]);
    }
    for (std::uint32_t i : object.mesh.indices) welded.indices.push_back(weldedIndex[object.positionOf[i]]);
    computeSmoothNormals(welded);
    for (std::size_t i = 0; i < object.mesh.normals.size(); ++i)
        if (object.needsNormal[i]) object.mesh.normals[i] = welded.normals[weldedIndex[object.positionOf[i]]];
}

void ObjReader::bakeUvTransform(Mesh& mesh, const obj::MtlEntry& entry) {
    for (glm::vec2& uv : mesh.uvs) {
        glm::vec2 wavefront{uv.x, 1.0f - uv.y}; // back to OBJ's v-up convention
        wavefront = wavefront * entry.uvScale + entry.uvOffset;
        uv = {wavefront.x, 1.0f - wavefront.y};
    }
}

} // namespace

std::vector<Object> loadObj(const std::string& path, const LoadOptions& options) {
    obj::FileText file;
    std::string reason;
    if (!file.open(path, reason)) throw inputError(path, 0, "cannot open: " + reason);
    LoadWarnings warnings(options);
    return ObjReader(path, file.text(), warnings).read();
}

} // namespace phong
