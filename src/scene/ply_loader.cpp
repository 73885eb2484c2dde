// PLY → phong::Objects (see mesh_formats.hpp). Consumes a .ply file: the header's elements
// and properties, then their values as text or as little- or big-endian binary. Produces one
// Object: positions, normals (the file's, else smooth ones), uvs (stored as (u, 1 − v), the
// OBJ convention that MeshLab and Blender write), vertex colours (red green blue: an integer
// type scaled by its largest value, uchar by 255; float as it is; alpha ignored) and triangles.
//
// Strict where the file is damaged: a header line that is not PLY 1.0, an unknown type, a
// value that is not a number of its type, an index out of range, a file that ends before its
// elements do — each an error naming the header line, or the element and its number.
#include "scene/load_warnings.hpp"
#include "scene/mesh_formats.hpp"
#include "scene/obj_parse.hpp"
#include "scene/polygon.hpp"

#include <phong/limits.hpp>

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace phong {
namespace {

enum class Type { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

struct TypeName {
    const char* name;
    Type type;
};
constexpr std::array<TypeName, 16> kTypes{{{"char", Type::Int8},
                                           {"int8", Type::Int8},
                                           {"uchar", Type::Uint8},
                                           {"uint8", Type::Uint8},
                                           {"short", Type::Int16},
                                           {"int16", Type::Int16},
                                           {"ushort", Type::Uint16},
                                           {"uint16", Type::Uint16},
                                           {"int", Type::Int32},
                                           {"int32", Type::Int32},
                                           {"uint", Type::Uint32},
                                           {"uint32", Type::Uint32},
                                           {"float", Type::Float32},
                                           {"float32", Type::Float32},
                                           {"double", Type::Float64},
                                           {"float64", Type::Float64}}};

std::size_t sizeOf(Type t) {
    switch (t) {
    case Type::Int8:
    case Type::Uint8:
        return 1;
    case Type::Int16:
    case Type::Uint16:
        return 2;
    case Type::Float64:
        return 8;
    default:
        return 4;
    }
}

bool isInteger(Type t) { return t != Type::Float32 && t != Type::Float64; }

// What a colour component of type `t` is divided by: full intensity is the type's largest value.
double largestValue(Type t) {
    switch (t) {
    case Type::Int8:
        return 127.0;
    case Type::Uint8:
        return 255.0;
    case Type::Int16:
        return 32767.0;
    case Type::Uint16:
        return 65535.0;
    case Type::Int32:
        return 2147483647.0;
    case Type::Uint32:
        return 4294967295.0;
    default:
        return 1.0;
    }
}

// Whether integer type `t` holds v: an ASCII number is checked as a binary one is by its size
// (a count or an index of 2e31 would not fit the integers it is converted to).
bool holds(Type t, double v) {
    const bool isSigned = t == Type::Int8 || t == Type::Int16 || t == Type::Int32;
    return v <= largestValue(t) && v >= (isSigned ? -largestValue(t) - 1.0 : 0.0);
}

struct Property {
    std::string name;
    Type type = Type::Float32;
    bool list = false;
    Type countType = Type::Uint8;
};

struct Element {
    std::string name;
    std::size_t count = 0;
    std::vector<Property> properties;
};

enum class Format { Ascii, LittleEndian, BigEndian };

struct Header {
    Format format = Format::Ascii;
    std::vector<Element> elements;
    std::size_t bodyOffset = 0; // the first byte after `end_header\n`
    int bodyLine = 0;           // its line number (ASCII)
};

// Reads the values of the body, in either encoding, with where each one was for errors.
class Values {
  public:
    Values(const std::string& path, const std::string& text, const Header& h)
        : path_(path), text_(text), format_(h.format), pos_(h.bodyOffset), line_(h.bodyLine) {}

    // The next value of type `t`; `what` names it for errors ("vertex 12").
    double next(Type t, const std::string& what) {
        return format_ == Format::Ascii ? nextText(t, what) : nextBinary(t, what);
    }
    // Whether `count` more values of at least `t`'s size can still be there (a count that the
    // file cannot hold is refused before anything is allocated for it).
    bool room(std::size_t count, Type t) const {
        std::size_t left = text_.size() - std::min(pos_, text_.size());
        return count <= left / (format_ == Format::Ascii ? 2 : sizeOf(t)); // ASCII: a digit and a space
    }
    Error error(const std::string& what) const { return inputError(path_, format_ == Format::Ascii ? line_ : 0, what); }

  private:
    double nextText(Type t, const std::string& what) {
        while (pos_ < text_.size() && std::isspace((unsigned char)text_[pos_]))
            if (text_[pos_++] == '\n') ++line_;
        std::size_t start = pos_;
        while (pos_ < text_.size() && !std::isspace((unsigned char)text_[pos_])) ++pos_;
        if (start == pos_) throw error("the file ends inside " + what);
        std::string_view token(text_.data() + start, pos_ - start);
        double value = 0.0;
        auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
        if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(value) ||
            (isInteger(t) && (value != std::floor(value) || !holds(t, value))))
            throw error("bad value '" + std::string(token) + "' in " + what);
        return value;
    }

    double nextBinary(Type t, const std::string& what) {
        std::size_t n = sizeOf(t);
        if (pos_ + n > text_.size()) throw error("the file ends inside " + what);
        std::uint8_t b[8];
        std::memcpy(b, text_.data() + pos_, n);
        pos_ += n;
        if ((format_ == Format::BigEndian) != (std::endian::native == std::endian::big))
            for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
        auto as = [&](auto v) {
            std::memcpy(&v, b, sizeof v);
            return double(v);
        };
        double value = 0.0;
        switch (t) {
        case Type::Int8:
            value = as(std::int8_t());
            break;
        case Type::Uint8:
            value = as(std::uint8_t());
            break;
        case Type::Int16:
            value = as(std::int16_t());
            break;
        case Type::Uint16:
            value = as(std::uint16_t());
            break;
        case Type::Int32:
            value = as(std::int32_t());
            break;
        case Type::Uint32:
            value = as(std::uint32_t());
            break;
        case Type::Float32:
            value = as(float());
            break;
        case Type::Float64:
            value = as(double());
            break;
        }
        if (!std::isfinite(value)) throw error("a value in " + what + " is not finite");
        return value;
    }

    const std::string& path_;
    const std::string& text_;
    Format format_;
    std::size_t pos_;
    int line_;
};

Type typeNamed(const std::string& path, int line, std::string_view name) {
    for (const TypeName& t : kTypes)
        if (name == t.name) return t.type;
    throw inputError(path, line, "unknown property type '" + std::string(name) + "'");
}

Header readHeader(const std::string& path, const std::string& text) {
    Header h;
    std::size_t pos = 0;
    int line = 0;
    bool formatSeen = false;
    for (;;) {
        if (pos >= text.size()) throw inputError(path, line, "the header has no end_header");
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string_view row(text.data() + pos, end - pos);
        pos = end + 1;
        ++line;
        if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
        std::vector<std::string_view> w = obj::splitWhitespace(row);
        if (line == 1) {
            if (w.size() != 1 || w[0] != "ply") throw inputError(path, 1, "not a PLY file (expected 'ply')");
            continue;
        }
        if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
        if (w[0] == "end_header") break;
        if (w[0] == "format") {
            if (w.size() != 3 || w[2] != "1.0")
                throw inputError(path, line, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
            if (w[1] == "ascii")
                h.format = Format::Ascii;
            else if (w[1] == "binary_little_endian")
                h.format = Format::LittleEndian;
            else if (w[1] == "binary_big_endian")
                h.format = Format::BigEndian;
            else
                throw inputError(path, line, "unknown format '" + std::string(w[1]) + "'");
            formatSeen = true;
        } else if (w[0] == "element") {
            std::size_t count = 0;
            if (w.size() != 3 ||
                std::from_chars(w[2].data(), w[2].data() + w[2].size(), count).ptr != w[2].data() + w[2].size())
                throw inputError(path, line, "expected 'element NAME COUNT'");
            if (count > kMaxVertices)
                throw inputError(path, line,
                                 "more than the limit of " + std::to_string(kMaxVertices) + " elements (kMaxVertices)");
            h.elements.push_back({std::string(w[1]), count, {}});
        } else if (w[0] == "property") {
            if (h.elements.empty()) throw inputError(path, line, "'property' before any 'element'");
            Property p;
            if (w.size() == 5 && w[1] == "list") {
                p.list = true;
                p.countType = typeNamed(path, line, w[2]);
                p.type = typeNamed(path, line, w[3]);
                if (!isInteger(p.countType)) throw inputError(path, line, "a list's count must have an integer type");
                p.name = std::string(w[4]);
            } else if (w.size() == 3) {
                p.type = typeNamed(path, line, w[1]);
                p.name = std::string(w[2]);
            } else {
                throw inputError(path, line, "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
            }
            h.elements.back().properties.push_back(p);
        } else {
            throw inputError(path, line, "unknown header line '" + std::string(w[0]) + "'");
        }
    }
    if (!formatSeen) throw inputError(path, 2, "the header has no 'format' line");
    h.bodyOffset = std::min(pos, text.size());
    h.bodyLine = line + 1;
    return h;
}

// Where each vertex property phong uses is in an element's property list (−1 = absent).
struct VertexLayout {
    int x = -1, y = -1, z = -1, nx = -1, ny = -1, nz = -1, u = -1, v = -1, red = -1, green = -1, blue = -1;
};

VertexLayout layoutOf(const Element& e) {
    VertexLayout l;
    for (int i = 0; i < int(e.properties.size()); ++i) {
        const std::string& n = e.properties[std::size_t(i)].name;
        int* slot = n == "x"                                     ? &l.x
                    : n == "y"                                   ? &l.y
                    : n == "z"                                   ? &l.z
                    : n == "nx"                                  ? &l.nx
                    : n == "ny"                                  ? &l.ny
                    : n == "nz"                                  ? &l.nz
                    : (n == "u" || n == "s" || n == "texture_u") ? &l.u
                    : (n == "v" || n == "t" || n == "texture_v") ? &l.v
                    : n == "red"                                 ? &l.red
                    : n == "green"                               ? &l.green
                    : n == "blue"                                ? &l.blue
                                                                 : nullptr;
        if (slot && !e.properties[std::size_t(i)].list) *slot = i;
    }
    return l;
}

class PlyReader {
  public:
    PlyReader(const std::string& path, std::string text, LoadWarnings& warnings)
        : path_(path), text_(std::move(text)), header_(readHeader(path_, text_)), values_(path_, text_, header_),
          warnings_(warnings) {}

    Mesh read() {
        bool hasVertices = false;
        for (const Element& e : header_.elements) {
            if (e.name == "vertex")
                vertices(e), hasVertices = true;
            else if (e.name == "face")
                faces(e);
            else
                skip(e);
        }
        if (!hasVertices) throw inputError(path_, 0, "has no 'vertex' element");
        if (mesh_.indices.empty()) throw inputError(path_, 0, "contains no faces");
        if (mesh_.normals.empty()) computeSmoothNormals(mesh_);
        mesh_.name = std::filesystem::path(path_).stem().string();
        return std::move(mesh_);
    }

  private:
    std::string name(const Element& e, std::size_t i) const { return e.name + " " + std::to_string(i); }

    // A list property: its count, then that many values (returned in `items`).
    void list(const Property& p, const std::string& what, std::vector<double>& items) {
        double count = values_.next(p.countType, what);
        if (count < 0.0 || !values_.room(std::size_t(count), p.type))
            throw values_.error("a list in " + what + " is longer than the rest of the file");
        items.resize(std::size_t(count));
        for (double& x : items) x = values_.next(p.type, what);
    }

    void vertices(const Element& e) {
        VertexLayout l = layoutOf(e);
        if (l.x < 0 || l.y < 0 || l.z < 0) throw inputError(path_, 0, "element 'vertex' has no x, y and z properties");
        bool normals = l.nx >= 0 && l.ny >= 0 && l.nz >= 0, uvs = l.u >= 0 && l.v >= 0;
        bool colours = l.red >= 0 && l.green >= 0 && l.blue >= 0;
        if (!colours && (l.red >= 0 || l.green >= 0 || l.blue >= 0))
            warnings_.warn(path_, 0, "vertex colours", "vertex colours need red, green and blue: not drawn");
        if (!values_.room(e.count, Type::Int8))
            throw values_.error("element 'vertex' has more vertices than the file holds");
        std::vector<double> row(e.properties.size()), items;
        for (std::size_t i = 0; i < e.count; ++i) {
            std::string what = name(e, i);
            for (std::size_t k = 0; k < e.properties.size(); ++k)
                if (e.properties[k].list)
                    list(e.properties[k], what, items);
                else
                    row[k] = values_.next(e.properties[k].type, what);
            glm::dvec3 p{row[std::size_t(l.x)], row[std::size_t(l.y)], row[std::size_t(l.z)]};
            if (glm::any(glm::greaterThan(glm::abs(p), glm::dvec3(3.4e38))))
                throw values_.error("a position in " + what + " is past float's range");
            mesh_.positions.push_back(glm::vec3(p));
            if (normals) {
                glm::vec3 n{float(row[std::size_t(l.nx)]), float(row[std::size_t(l.ny)]),
                            float(row[std::size_t(l.nz)])};
                mesh_.normals.push_back(glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 1.0f, 0.0f));
            }
            if (uvs) mesh_.uvs.push_back({float(row[std::size_t(l.u)]), 1.0f - float(row[std::size_t(l.v)])});
            if (colours) mesh_.colours.push_back(colourOf(e, l, row, what));
        }
    }

    // red green blue of one vertex row, in [0, 1] for integer types.
    glm::vec3 colourOf(const Element& e, const VertexLayout& l, const std::vector<double>& row,
                       const std::string& what) {
        glm::vec3 c;
        const int at[3] = {l.red, l.green, l.blue};
        for (int k = 0; k < 3; ++k) {
            const std::size_t i = std::size_t(at[k]);
            const double x = row[i] / largestValue(e.properties[i].type);
            if (x < 0.0 || x > 3.4e38)
                throw values_.error("a vertex colour in " + what + " is below 0 or past float's range");
            c[k] = float(x);
        }
        return c;
    }

    void faces(const Element& e) {
        int indices = -1;
        for (int k = 0; k < int(e.properties.size()); ++k)
            if (e.properties[std::size_t(k)].list && (e.properties[std::size_t(k)].name == "vertex_indices" ||
                                                      e.properties[std::size_t(k)].name == "vertex_index"))
                indices = k;
        if (indices < 0) throw inputError(path_, 0, "element 'face' has no vertex_indices list");
        if (!isInteger(e.properties[std::size_t(indices)].type))
            throw inputError(path_, 0, "vertex_indices must have an integer type");
        if (!values_.room(e.count, Type::Int8))
            throw values_.error("element 'face' has more faces than the file holds");
        std::vector<double> items;
        std::vector<glm::vec3> polygon;
        std::vector<std::array<std::uint32_t, 3>> triangles;
        for (std::size_t i = 0; i < e.count; ++i) {
            std::string what = name(e, i);
            for (std::size_t k = 0; k < e.properties.size(); ++k) {
                if (!e.properties[k].list) {
                    values_.next(e.properties[k].type, what);
                    continue;
                }
                list(e.properties[k], what, items);
                if (int(k) == indices) face(what, items, polygon, triangles);
            }
        }
    }

    void face(const std::string& what, const std::vector<double>& items, std::vector<glm::vec3>& polygon,
              std::vector<std::array<std::uint32_t, 3>>& triangles) {
        if (items.size() < 3)
            throw values_.error(what + " has " + std::to_string(items.size()) + " corners (at least 3)");
        polygon.clear();
        for (double x : items) {
            if (x < 0.0 || x >= double(mesh_.positions.size())) // x is an int or uint (the header's rule)
                throw values_.error("vertex index " + std::to_string(std::int64_t(x)) + " in " + what +
                                    " out of range (" + std::to_string(mesh_.positions.size()) + " vertices)");
            polygon.push_back(mesh_.positions[std::size_t(x)]);
        }
        if (mesh_.indices.size() / 3 + items.size() - 2 > kMaxTriangles)
            throw values_.error("more than the limit of " + std::to_string(kMaxTriangles) +
                                " triangles (kMaxTriangles)");
        triangles.clear();
        if (!triangulate(polygon, triangles))
            warnings_.warn(path_, 0, "large concave polygon",
                           what + ": a concave polygon of " + std::to_string(items.size()) + " corners drawn as a fan");
        for (const auto& t : triangles)
            for (std::uint32_t k : t) mesh_.indices.push_back(std::uint32_t(items[k]));
    }

    void skip(const Element& e) {
        std::vector<double> items;
        if (!values_.room(e.count, Type::Int8)) throw values_.error("element '" + e.name + "' is longer than the file");
        for (std::size_t i = 0; i < e.count; ++i)
            for (const Property& p : e.properties)
                if (p.list)
                    list(p, name(e, i), items);
                else
                    values_.next(p.type, name(e, i));
    }

    std::string path_;
    std::string text_;
    Header header_;
    Values values_;
    LoadWarnings& warnings_;
    Mesh mesh_;
};

} // namespace

std::vector<Object> loadPly(const std::string& path, const LoadOptions& options) {
    std::string text, reason;
    if (!obj::readWholeFile(path, text, reason)) throw inputError(path, 0, "cannot open: " + reason);
    LoadWarnings warnings(options);
    Object object;
    object.mesh = std::make_shared<const Mesh>(PlyReader(path, std::move(text), warnings).read());
    return {std::move(object)};
}

} // namespace phong
