// STL → phong::Objects (see mesh_formats.hpp). Consumes a binary or an ASCII .stl; produces
// one Object of flat-shaded triangles (each its own three vertices, the normal of its
// corners: STL's stored normals are often zero or stale, and the corners are what is drawn).
//
// Which encoding: binary when the size is exactly 84 + 50 × the count in bytes 80..83 (many
// binary files start with "solid" too); else ASCII when it starts with "solid"; else a
// truncated binary file, which is an error.
#include "scene/load_warnings.hpp"
#include "scene/mesh_formats.hpp"
#include "scene/obj_parse.hpp"

#include <phong/limits.hpp>

#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace phong {
namespace {

void addTriangle(Mesh& mesh, const glm::vec3 (&p)[3]) {
    glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 1.0f, 0.0f);
    for (const glm::vec3& corner : p) {
        mesh.indices.push_back(std::uint32_t(mesh.positions.size()));
        mesh.positions.push_back(corner);
        mesh.normals.push_back(n);
    }
}

Mesh readBinary(const std::string& path, const std::string& text, std::uint32_t count) {
    if (count > kMaxTriangles)
        throw inputError(path, 0,
                         "more than the limit of " + std::to_string(kMaxTriangles) + " triangles (kMaxTriangles)");
    Mesh mesh;
    for (std::size_t t = 0; t < count; ++t) {
        const char* record = text.data() + 84 + 50 * t; // normal (ignored), 3 corners, attribute bytes
        glm::vec3 p[3];
        for (int k = 0; k < 3; ++k) {
            float xyz[3];
            std::memcpy(xyz, record + 12 + 12 * k, 12); // little-endian, as x86 and ARM are
            if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
                throw inputError(path, 0, "triangle " + std::to_string(t) + " has a non-finite corner");
            p[k] = {xyz[0], xyz[1], xyz[2]};
        }
        addTriangle(mesh, p);
    }
    return mesh;
}

// solid NAME / facet normal N N N / outer loop / vertex X Y Z ×3 / endloop / endfacet / endsolid
Mesh readAscii(const std::string& path, std::string text) {
    obj::StatementReader in(path, std::move(text));
    Mesh mesh;
    obj::Statement s;
    enum class Expect { Solid, Facet, Loop, Vertex, EndLoop, EndFacet } expect = Expect::Solid;
    glm::vec3 corners[3];
    int corner = 0;
    auto need = [&](const char* what) {
        return in.error(s, "expected " + std::string(what) + ", got '" + std::string(s.keyword) + "'");
    };
    while (in.next(s)) {
        switch (expect) {
        case Expect::Solid:
            if (s.keyword != "solid") throw need("'solid'");
            expect = Expect::Facet;
            break;
        case Expect::Facet:
            if (s.keyword == "endsolid") {
                expect = Expect::Solid;
                break;
            }
            if (s.keyword != "facet" || s.args.size() != 4 || s.args[0] != "normal")
                throw need("'facet normal X Y Z' or 'endsolid'");
            in.vec3(s, 1); // checked, then ignored
            if (mesh.indices.size() / 3 >= kMaxTriangles)
                throw in.error(s, "more than the limit of " + std::to_string(kMaxTriangles) +
                                      " triangles (kMaxTriangles)");
            expect = Expect::Loop;
            break;
        case Expect::Loop:
            if (s.keyword != "outer" || s.args.size() != 1 || s.args[0] != "loop") throw need("'outer loop'");
            expect = Expect::Vertex;
            corner = 0;
            break;
        case Expect::Vertex:
            if (s.keyword != "vertex" || s.args.size() != 3) throw need("'vertex X Y Z'");
            corners[corner++] = in.vec3(s, 0);
            if (corner == 3) expect = Expect::EndLoop;
            break;
        case Expect::EndLoop:
            if (s.keyword != "endloop") throw need("'endloop' (an STL facet has 3 vertices)");
            expect = Expect::EndFacet;
            break;
        case Expect::EndFacet:
            if (s.keyword != "endfacet") throw need("'endfacet'");
            addTriangle(mesh, corners);
            expect = Expect::Facet;
            break;
        }
    }
    if (expect != Expect::Solid) throw inputError(path, 0, "the file ends inside a solid (no 'endsolid')");
    return mesh;
}

} // namespace

std::vector<Object> loadStl(const std::string& path, const LoadOptions& options) {
    std::string text, reason;
    if (!obj::readWholeFile(path, text, reason)) throw inputError(path, 0, "cannot open: " + reason);
    LoadWarnings warnings(options);
    std::uint32_t count = 0;
    if (text.size() >= 84) std::memcpy(&count, text.data() + 80, 4);
    Mesh mesh;
    if (text.size() >= 84 && text.size() == 84 + 50 * std::uint64_t(count))
        mesh = readBinary(path, text, count);
    else if (text.starts_with("solid"))
        mesh = readAscii(path, std::move(text));
    else if (text.size() < 84)
        throw inputError(path, 0,
                         "truncated binary STL: " + std::to_string(text.size()) + " bytes, the header needs 84");
    else
        throw inputError(path, 0,
                         "binary STL of " + std::to_string(count) + " triangles needs " +
                             std::to_string(84 + 50 * std::uint64_t(count)) + " bytes, the file has " +
                             std::to_string(text.size()));
    if (mesh.indices.empty()) throw inputError(path, 0, "contains no triangles");
    mesh.name = std::filesystem::path(path).stem().string();
    Object object;
    object.mesh = std::make_shared<const Mesh>(std::move(mesh));
    return {std::move(object)};
}

} // namespace phong
