// phong.Mesh and phong.Texture from numpy arrays. Consumes C-contiguous arrays (a strided
// view is a TypeError, never read with the wrong strides), copied into phong's own storage; converts real-number dtypes
// to float32 and integer ones to uint32; refuses other dtypes with TypeError and bad shapes,
// non-finite values or out-of-range indices with phong.UsageError (a ValueError), before anything
// reaches a renderer.
#include "bindings.hpp"

#include <phong/error.hpp>
#include <phong/limits.hpp>
#include <phong/load.hpp>
#include <phong/mesh.hpp>
#include <phong/texture.hpp>

#include <cmath>
#include <cstring>

namespace phong::python {

namespace {

// `object` as a 2-D array of `columns` columns whose dtype kind is one of `kinds` ("fiu": real
// numbers, "iu": integers); TypeError naming `what` and `expected` otherwise.
py::array rows(const std::string& what, const py::handle& object, py::ssize_t columns, const char* kinds,
               const char* expected) {
    py::array a = py::array::ensure(object);
    if (!a) throw py::type_error(what + ": expected a numpy array (" + expected + ")");
    if (std::string(kinds).find(a.dtype().kind()) == std::string::npos)
        throw py::type_error(what + ": expected " + expected + ", got dtype " + std::string(py::str(a.dtype())));
    if (a.ndim() != 2 || a.shape(1) != columns)
        throw usageError(what + ": expected shape (N, " + std::to_string(columns) + "), got " + shapeText(a));
    requireContiguous(what, a);
    return a;
}

template <glm::length_t N>
std::vector<glm::vec<N, float>> floatRows(const std::string& what, const py::handle& object) {
    py::array any = rows(what, object, N, "fiu", "float32 values");
    auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(any);
    if (std::size_t(a.shape(0)) > kMaxVertices)
        throw usageError(what + ": more than the limit of " + std::to_string(kMaxVertices) +
                         " vertices (kMaxVertices)");
    auto in = a.unchecked<2>();
    std::vector<glm::vec<N, float>> out(std::size_t(a.shape(0)));
    for (py::ssize_t i = 0; i < a.shape(0); ++i)
        for (glm::length_t c = 0; c < N; ++c) {
            float x = in(i, c);
            if (!std::isfinite(x))
                throw usageError(what + ": row " + std::to_string(i) + " is not finite (NaN or infinity)");
            out[std::size_t(i)][c] = x;
        }
    return out;
}

std::vector<std::uint32_t> indexRows(const py::handle& object, std::size_t vertices) {
    py::array any = rows("Mesh: indices", object, 3, "iu", "uint32 indices (an integer dtype)");
    auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(any);
    if (std::size_t(a.shape(0)) > kMaxTriangles)
        throw usageError("Mesh: indices: more than the limit of " + std::to_string(kMaxTriangles) +
                         " triangles (kMaxTriangles)");
    auto in = a.unchecked<2>();
    std::vector<std::uint32_t> out;
    out.reserve(std::size_t(a.shape(0)) * 3);
    for (py::ssize_t i = 0; i < a.shape(0); ++i)
        for (int c = 0; c < 3; ++c) {
            std::int64_t k = in(i, c);
            if (k < 0 || std::uint64_t(k) >= vertices)
                throw usageError("Mesh: indices: row " + std::to_string(i) + " refers to vertex " + std::to_string(k) +
                                 ", but there are " + std::to_string(vertices) + " vertices");
            out.push_back(std::uint32_t(k));
        }
    return out;
}

// An unsigned array's values above int64's range wrap when cast; refuse them before the cast.
void refuseHugeUnsigned(const py::handle& object) {
    py::array a = py::array::ensure(object);
    if (a && a.dtype().kind() == 'u' && a.dtype().itemsize() == 8 && a.size() > 0 &&
        py::int_(a.attr("max")()).cast<unsigned long long>() > (1ULL << 62))
        throw usageError("Mesh: indices: a value is far beyond the vertex count");
}

// Vertex colours: one (r, g, b) ≥ 0 row per position.
std::vector<glm::vec3> colourRows(const py::object& colours, std::size_t n) {
    std::vector<glm::vec3> rows = floatRows<3>("Mesh: colours", colours);
    if (rows.size() != n) throw usageError("Mesh: colours: expected one row per position (" + std::to_string(n) + ")");
    for (std::size_t i = 0; i < n; ++i)
        if (rows[i].r < 0.0f || rows[i].g < 0.0f || rows[i].b < 0.0f)
            throw usageError("Mesh: colours: row " + std::to_string(i) + " is below 0");
    return rows;
}

std::shared_ptr<Mesh> makeMesh(const py::handle& positions, const py::object& normals, const py::object& uvs,
                               const py::object& indices, const std::string& name, const py::object& colours) {
    auto mesh = std::make_shared<Mesh>();
    mesh->name = name;
    mesh->positions = floatRows<3>("Mesh: positions", positions);
    const std::size_t n = mesh->positions.size();
    if (indices.is_none()) { // a triangle list: vertex 3t, 3t+1, 3t+2 make triangle t
        if (n % 3 != 0) throw usageError("Mesh: without indices, positions must hold 3 vertices per triangle");
        for (std::size_t i = 0; i < n; ++i) mesh->indices.push_back(std::uint32_t(i));
    } else {
        refuseHugeUnsigned(indices);
        mesh->indices = indexRows(indices, n);
    }
    if (!uvs.is_none()) {
        mesh->uvs = floatRows<2>("Mesh: uvs", uvs);
        if (mesh->uvs.size() != n)
            throw usageError("Mesh: uvs: expected one row per position (" + std::to_string(n) + ")");
    }
    if (!colours.is_none()) mesh->colours = colourRows(colours, n);
    if (normals.is_none()) {
        computeSmoothNormals(*mesh);
        return mesh;
    }
    mesh->normals = floatRows<3>("Mesh: normals", normals);
    if (mesh->normals.size() != n)
        throw usageError("Mesh: normals: expected one row per position (" + std::to_string(n) + ")");
    for (std::size_t i = 0; i < n; ++i) {
        if (glm::length(mesh->normals[i]) == 0.0f)
            throw usageError("Mesh: normals: row " + std::to_string(i) + " is zero");
        mesh->normals[i] = glm::normalize(mesh->normals[i]);
    }
    return mesh;
}

template <glm::length_t N> py::array vectorArray(const std::vector<glm::vec<N, float>>& v) {
    py::array_t<float> a({py::ssize_t(v.size()), py::ssize_t(N)});
    if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(v[0]));
    return a;
}

py::array indexArray(const std::vector<std::uint32_t>& indices) {
    py::array_t<std::uint32_t> a({py::ssize_t(indices.size() / 3), py::ssize_t(3)});
    if (!indices.empty()) std::memcpy(a.mutable_data(), indices.data(), indices.size() * sizeof(indices[0]));
    return a;
}

const char* kMeshDoc = R"(An indexed triangle mesh: what the chapter's vertex shader reads.

Mesh(positions, normals=None, uvs=None, indices=None, name="", colours=None)

positions: (N, 3) float32 in object space; normals: (N, 3), normalized here (None: area-weighted
smooth normals); uvs: (N, 2), t = 0 is the texture's top row (None: (0, 0)); indices: (M, 3)
uint32, counter-clockwise = front (None: positions are a triangle list, 3 per triangle);
colours: (N, 3) vertex colours >= 0 that multiply md (None: white).
Any real dtype is converted to float32 and any integer dtype to uint32; other dtypes raise
TypeError. A wrong shape, NaN or infinity, a zero normal or an index out of range raises
phong.UsageError (a ValueError). Arrays must be C-contiguous (a strided view such as
a[:, ::2] raises TypeError; numpy.ascontiguousarray makes one); the data is copied.
A Mesh is immutable: its properties return copies.)";

} // namespace

void bindMesh(py::module_& m) {
    py::class_<Mesh, std::shared_ptr<Mesh>>(m, "Mesh", kMeshDoc)
        .def(py::init(&makeMesh), py::arg("positions"), py::arg("normals") = py::none(), py::arg("uvs") = py::none(),
             py::arg("indices") = py::none(), py::arg("name") = "", py::arg("colours") = py::none())
        .def_property_readonly(
            "positions", [](const Mesh& s) { return vectorArray(s.positions); },
            "(N, 3) float32 copy of the object-space positions")
        .def_property_readonly(
            "normals", [](const Mesh& s) { return vectorArray(s.normals); }, "(N, 3) float32 copy of the unit normals")
        .def_property_readonly(
            "uvs", [](const Mesh& s) { return vectorArray(s.uvs); },
            "(N, 2) float32 copy of the texture coordinates ((0, 2) when the mesh has none)")
        .def_property_readonly(
            "colours", [](const Mesh& s) { return vectorArray(s.colours); },
            "(N, 3) float32 copy of the vertex colours ((0, 3) when the mesh has none)")
        .def_property_readonly(
            "indices", [](const Mesh& s) { return indexArray(s.indices); },
            "(M, 3) uint32 copy of the triangles' vertex indices")
        .def_property_readonly(
            "name", [](const Mesh& s) { return s.name; }, "where the mesh came from")
        .def_property_readonly("vertex_count", [](const Mesh& s) { return s.positions.size(); })
        .def_property_readonly("triangle_count", &Mesh::triangleCount)
        .def(
            "bounds",
            [](const Mesh& s) {
                Bounds b = bounds(s);
                return py::make_tuple(b.min, b.max);
            },
            "The object-space bounding box as (min, max), each (x, y, z).")
        .def("__repr__", [](const Mesh& s) {
            return "<phong.Mesh '" + s.name + "': " + std::to_string(s.positions.size()) + " vertices, " +
                   std::to_string(s.triangleCount()) + " triangles>";
        });

    py::class_<Texture, std::shared_ptr<Texture>>(m, "Texture", R"(An RGBA8 colour map with its mip chain.

Texture(array, wrap="repeat", filter="trilinear", name="")

array: (H, W, 3) or (H, W, 4) uint8, top row first (alpha 255 where there are 3 channels);
other dtypes raise TypeError, other shapes phong.UsageError. wrap: repeat|clamp; filter:
trilinear|bilinear|nearest. The mip chain is Mesa's glGenerateMipmap's, as for files.)")
        .def(py::init([](const py::handle& array, const std::string& wrap, const std::string& filter,
                         const std::string& name) {
                 Image base = imageFromArray("Texture: array", array);
                 auto t = std::make_shared<Texture>(Texture::fromImage(std::move(base), name.empty() ? "array" : name));
                 t->wrap = Wrap(parseChoice("Texture: wrap", wrap, {"repeat", "clamp"}));
                 t->filter = Filter(parseChoice("Texture: filter", filter, {"trilinear", "bilinear", "nearest"}));
                 return t;
             }),
             py::arg("array"), py::arg("wrap") = "repeat", py::arg("filter") = "trilinear", py::arg("name") = "")
        .def_static(
            "load",
            [](const std::string& path) {
                return std::make_shared<Texture>(Texture::fromImage(readImage(path), path));
            },
            py::arg("path"), "A PNG, JPEG, TGA, BMP or WebP file as a texture (phong.InputError for a bad file).")
        .def_property_readonly("width", &Texture::width)
        .def_property_readonly("height", &Texture::height)
        .def_property_readonly(
            "levels", [](const Texture& t) { return t.levels.size(); }, "the mip chain's length")
        .def_property_readonly("name", [](const Texture& t) { return t.name; })
        .def_property_readonly(
            "array", [](const Texture& t) { return imageArray(std::make_unique<Image>(t.levels.at(0))); },
            "(H, W, 4) uint8 copy of the base level")
        .def("__repr__", [](const Texture& t) {
            return "<phong.Texture '" + t.name + "' " + std::to_string(t.width()) + "x" + std::to_string(t.height()) +
                   ">";
        });
}

} // namespace phong::python
