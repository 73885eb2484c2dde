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
// - Vertices are de-duplicated per (v, vt, vn) triple, per object (obj_objects.hpp): a table
//   indexed by the position holds the first vertex made from it, and only a position with
//   several (vt, vn) pairs (a uv or normal seam) goes on to a hash map — no hash per corner.
// - Normals: a vertex without vn (or whose vn is zero) gets the area-weighted smooth normal
//   of computeSmoothNormals over *all* the object's triangles around its OBJ position index;
//   vertices that have a vn keep it (normalized).
// - Parallel (design notes, "Parallel OBJ loading"): chunks of the file are parsed on
//   LoadOptions::threads threads (obj_chunks.hpp) and consumed in file order here: a plain
//   chunk from its arrays, any other statement by statement. So messages, lines, warnings and
//   meshes are the sequential reader's, byte for byte, for any thread count.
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
#include "scene/obj_chunks.hpp"
#include "scene/obj_objects.hpp"
#include "scene/obj_parse.hpp"
#include "scene/ordered_pipeline.hpp"
#include "scene/polygon.hpp"

#include <phong/limits.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string_view>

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

using obj::Corner;
using obj::ObjectBuilder;

// "v", "v/vt", "v//vn" or "v/vt/vn", for messages.
std::string formOf(const Corner& c) { return c.vt < 0 ? (c.vn < 0 ? "v" : "v//vn") : (c.vn < 0 ? "v/vt" : "v/vt/vn"); }

class ObjReader {
  public:
    ObjReader(const std::string& path, obj::FileText& file, LoadWarnings& warnings)
        : in_(path, file.text()), file_(file), warnings_(warnings) {}
    std::vector<Object> read(std::size_t chunkBytes, int threads);

  private:
    void readChunks(const std::vector<obj::ChunkSpan>& spans, int threads);
    void consume(const obj::ChunkParse& chunk, obj::ChunkSpan span);
    bool fits(const obj::ChunkParse& chunk) const;
    void applyPlain(const obj::ChunkParse& chunk, double chunksLeft);
    void plainFace(const obj::RawIndex* corners, std::size_t n, const std::array<std::size_t, 3>& before);
    void statement(const Statement& s);
    void vertex(const Statement& s);
    void vertexColour(const Statement& s, glm::vec3 colour);
    void face(const Statement& s);
    void materialLibraries(const Statement& s);
    void useMaterial(std::string_view name, int line);
    ObjectBuilder& currentObject();
    Corner corner(const Statement& s, std::string_view token);
    Material material(ObjectBuilder& object, obj::TextureCache& textures);
    int index(const Statement& s, std::string_view text, std::string_view token, std::size_t count,
              const char* what) const;
    void addTriangles(ObjectBuilder& object, int line);
    static void bakeUvTransform(Mesh& mesh, const obj::MtlEntry& entry);

    StatementReader in_; // for path, numbers and messages (chunks have readers of their own)
    obj::FileText& file_;
    LoadWarnings& warnings_;
    int linesBefore_ = 0; // in the chunks consumed so far
    std::vector<glm::vec3> positions_;
    std::vector<glm::vec3> colours_; // per position, once some v had a colour (white before it); else empty
    std::vector<glm::vec2> uvs_;
    std::vector<glm::vec3> normals_; // normalized; zero where the file's vn was zero
    obj::MaterialLibrary library_;
    std::vector<std::string> librariesRead_;
    obj::ObjectSet objects_;
    std::string material_; // the current `usemtl`; empty = default
    int usemtlLine_ = 0;
    ObjectBuilder* object_ = nullptr;     // material_'s builder; null after usemtl (so before any emplace_back)
    std::vector<float> numbers_;          // the current statement's, reused
    std::size_t triangles_ = 0;           // in all objects, against kMaxTriangles
    std::vector<Corner> corners_;         // the current face's corners
    std::vector<std::uint32_t> vertices_; // and mesh vertices
    std::vector<glm::vec3> polygon_;      // and positions, for triangulate
    std::vector<std::array<std::uint32_t, 3>> triangles_of_; // its triangles, as corner numbers
};

std::vector<Object> ObjReader::read(std::size_t chunkBytes, int threads) {
    if (in_.hadByteOrderMark()) warnings_.warn(in_.path(), 1, "BOM", "UTF-8 byte-order mark ignored");
    std::vector<obj::ChunkSpan> spans = obj::splitChunks(file_, in_.hadByteOrderMark() ? 3 : 0, chunkBytes);
    file_.release(file_.text().size());        // pages touched (BOM, long lines): chunks are read, not mapped
    readChunks(spans, loaderThreads(threads)); // (its chunks' arrays freed before finish: a lower peak)
    std::vector<ObjectBuilder>& objects = objects_.objects();
    if (objects.empty()) throw inputError(in_.path(), 0, "contains no faces");
    objects_.finish(positions_, colours_, uvs_, normals_);
    obj::TextureCache textures;
    std::vector<Object> result;
    for (ObjectBuilder& object : objects) {
        Object o;
        o.material = material(object, textures);
        object.mesh.name =
            object.materialName.empty() ? std::filesystem::path(in_.path()).stem().string() : object.materialName;
        o.mesh = std::make_shared<const Mesh>(std::move(object.mesh));
        result.push_back(std::move(o));
    }
    return result;
}

// Parses the chunks on `threads` threads and consumes them in file order.
void ObjReader::readChunks(const std::vector<obj::ChunkSpan>& spans, int threads) {
    std::vector<obj::ChunkParse> chunks(spans.size());
    // Consumed chunks' arrays are parsed into again: their memory is already there.
    std::vector<obj::ChunkParse> spare;
    std::mutex spareMutex;
    orderedPipeline(
        spans.size(), threads, 2 * std::size_t(threads) + 2,
        [&](std::size_t k) {
            {
                std::lock_guard lock(spareMutex);
                if (!spare.empty()) chunks[k] = std::move(spare.back()), spare.pop_back();
            }
            std::string reason;
            if (!file_.read(spans[k].begin, spans[k].end, chunks[k].bytes, chunks[k].text, reason))
                throw inputError(in_.path(), 0, "cannot read: " + reason);
            obj::parseChunk(chunks[k]);
        },
        [&](std::size_t k) {
            consume(chunks[k], spans[k]);
            std::lock_guard lock(spareMutex);
            spare.push_back(std::move(chunks[k]));
        });
}

// In file order: a plain chunk from its arrays when the counts and limits so far allow all of
// it; otherwise (and for every chunk that is not plain) statement by statement, as it always was.
void ObjReader::consume(const obj::ChunkParse& chunk, obj::ChunkSpan span) {
    if (chunk.plain && fits(chunk)) {
        const double left =
            double(file_.text().size() - span.end) / double(std::max<std::size_t>(span.end - span.begin, 1));
        applyPlain(chunk, left);
    } else {
        StatementReader reader(in_.path(), chunk.text, linesBefore_);
        Statement s;
        while (reader.next(s)) statement(s);
    }
    linesBefore_ += int(chunk.lines);
}

bool ObjReader::fits(const obj::ChunkParse& chunk) const {
    std::size_t before[3] = {positions_.size(), uvs_.size(), normals_.size()};
    for (std::size_t k = 0; k < 3; ++k)
        if (chunk.needed[k] > std::int64_t(before[k])) return false; // an index out of range: its error
    std::size_t elements = before[0] + before[1] + before[2];
    return elements + chunk.positions.size() + chunk.uvs.size() + chunk.normals.size() <= kMaxVertices &&
           triangles_ + chunk.triangles <= kMaxTriangles;
}

void ObjReader::applyPlain(const obj::ChunkParse& chunk, double chunksLeft) {
    std::array<std::size_t, 3> before{positions_.size(), uvs_.size(), normals_.size()};
    obj::reserveAhead(positions_, chunk.positions.size(), chunksLeft);
    obj::reserveAhead(uvs_, chunk.uvs.size(), chunksLeft);
    obj::reserveAhead(normals_, chunk.normals.size(), chunksLeft);
    if (!chunk.faceEnds.empty() && (chunk.materials.empty() || chunk.materials[0].faces > 0)) {
        ObjectBuilder& object = currentObject();
        obj::reserveAhead(object.mesh.indices, 3 * chunk.triangles, chunksLeft);
        // New vertices: one per triangle is more than a closed mesh makes (about one per two).
        obj::reserveAhead(object.cornerOf, chunk.triangles, chunksLeft);
    }
    positions_.insert(positions_.end(), chunk.positions.begin(), chunk.positions.end());
    uvs_.insert(uvs_.end(), chunk.uvs.begin(), chunk.uvs.end());
    normals_.insert(normals_.end(), chunk.normals.begin(), chunk.normals.end());
    std::size_t m = 0, first = 0;
    for (std::size_t f = 0; f <= chunk.faceEnds.size(); ++f) {
        for (; m < chunk.materials.size() && chunk.materials[m].faces == f; ++m)
            useMaterial(chunk.materials[m].name, linesBefore_ + chunk.materials[m].line + 1);
        if (f == chunk.faceEnds.size()) break;
        plainFace(chunk.corners.data() + 3 * first, chunk.faceEnds[f] - first, before);
        first = chunk.faceEnds[f];
    }
}

void ObjReader::plainFace(const obj::RawIndex* raw, std::size_t n, const std::array<std::size_t, 3>& before) {
    ObjectBuilder& object = currentObject();
    triangles_ += n - 2;
    corners_.resize(n);
    for (std::size_t i = 0; i < n; ++i, raw += 3) {
        Corner& c = corners_[i];
        c.v = int(obj::resolve(raw[0], before[0]));
        c.vt = raw[1] == obj::kAbsent ? -1 : int(obj::resolve(raw[1], before[1]));
        c.vn = raw[2] == obj::kAbsent ? -1 : int(obj::resolve(raw[2], before[2]));
    }
    addTriangles(object, 0); // n ≤ kMaxEarClippedCorners: no warning, no line needed
}

ObjectBuilder& ObjReader::currentObject() {
    if (!object_) object_ = &objects_.of(material_, usemtlLine_);
    return *object_;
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
    if (s.keyword == "usemtl") {
        if (s.rest.empty()) throw in_.error(s, "'usemtl' needs a material name");
        return useMaterial(s.rest, s.line);
    }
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
        normals_.push_back(obj::unitOrZero({x[0], x[1], x[2]}));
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
    ObjectBuilder& object = currentObject();
    std::size_t triangles = corners.size() - 2;
    if ((triangles_ += triangles) > kMaxTriangles)
        throw in_.error(s, "more than the limit of " + std::to_string(kMaxTriangles) + " triangles (kMaxTriangles)");
    // (kMaxTriangles keeps every object's vertices, at most 3 per triangle, within 32-bit indices.)
    addTriangles(object, s.line);
}

// The current face (corners_) as triangles of `object`: a triangle as it is, a polygon
// triangulated in its plane (a fan, with a warning at `line`, when concave and too large).
void ObjReader::addTriangles(ObjectBuilder& object, int line) {
    vertices_.clear();
    for (const Corner& c : corners_) vertices_.push_back(objects_.vertex(object, c, positions_.size()));
    if (corners_.size() == 3) { // (three push_backs: insert's memmove cost 5 % of a load)
        for (std::uint32_t v : vertices_) object.mesh.indices.push_back(v);
        return;
    }
    polygon_.clear();
    for (const Corner& c : corners_) polygon_.push_back(positions_[std::size_t(c.v)]);
    triangles_of_.clear();
    if (!triangulate(polygon_, triangles_of_))
        warnings_.warn(in_.path(), line, "large concave polygon",
                       "concave polygon of " + std::to_string(corners_.size()) + " corners (over " +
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

void ObjReader::useMaterial(std::string_view name, int line) {
    material_ = std::string(name);
    usemtlLine_ = line;
    object_ = nullptr;
}

void ObjReader::bakeUvTransform(Mesh& mesh, const obj::MtlEntry& entry) {
    for (glm::vec2& uv : mesh.uvs) {
        glm::vec2 wavefront{uv.x, 1.0f - uv.y}; // back to OBJ's v-up convention
        wavefront = wavefront * entry.uvScale + entry.uvOffset;
        uv = {wavefront.x, 1.0f - wavefront.y};
    }
}

} // namespace

std::vector<Object> obj::loadObjChunked(const std::string& path, const LoadOptions& options, std::size_t chunkBytes) {
    obj::FileText file;
    std::string reason;
    if (!file.open(path, reason)) throw inputError(path, 0, "cannot open: " + reason);
    LoadWarnings warnings(options);
    return ObjReader(path, file, warnings).read(chunkBytes, options.threads);
}

std::vector<Object> loadObj(const std::string& path, const LoadOptions& options) {
    return obj::loadObjChunked(path, options, obj::kChunkBytes);
}

} // namespace phong
