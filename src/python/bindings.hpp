// What the binding files of phong._phong share: the glm ↔ Python conversions (vectors are
// tuples, matrices numpy arrays), numpy arrays that own phong's images, option parsing, and
// each file's bind function. Only the public API (include/phong/) is used.
#pragma once

#include <phong/image.hpp>
#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <glm/glm.hpp>

#include <initializer_list>
#include <memory>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <string>
#include <vector>

namespace pybind11::detail {

// glm::vec2/3/4 ↔ a sequence of N numbers (tuple, list, numpy array); out as a tuple.
template <glm::length_t N> struct type_caster<glm::vec<N, float, glm::defaultp>> {
    using Vec = glm::vec<N, float, glm::defaultp>;
    PYBIND11_TYPE_CASTER(Vec, const_name("tuple[float, ...]"));

    bool load(handle src, bool) {
        if (!src || isinstance<str>(src) || !PySequence_Check(src.ptr())) return false;
        sequence items = reinterpret_borrow<sequence>(src);
        if (items.size() != std::size_t(N)) return false;
        for (glm::length_t i = 0; i < N; ++i) {
            object item = items[std::size_t(i)];
            double x = PyFloat_AsDouble(item.ptr());
            if (x == -1.0 && PyErr_Occurred()) {
                PyErr_Clear();
                return false;
            }
            value[i] = float(x);
        }
        return true;
    }
    static handle cast(const Vec& v, return_value_policy, handle) {
        tuple t(N);
        for (glm::length_t i = 0; i < N; ++i) t[std::size_t(i)] = float_(double(v[i]));
        return t.release();
    }
};

} // namespace pybind11::detail

namespace phong::python {

namespace py = pybind11;

// phong.Scene. Its objects and lights are Python lists of phong.Object and phong.Light, each
// its own C++ object: `o = scene.objects[0]` stays valid whatever the list does afterwards
// (a bound std::vector would hand out references into its storage, left dangling when it grows),
// and scene.objects[0].material.shininess = 8 changes the scene. frame() makes the C++ Scene.
struct PyScene {
    py::list objects;
    py::list lights;
    Camera camera;
    glm::vec4 background{0.1f, 0.1f, 0.1f, 1.0f};

    Scene frame() const; // TypeError naming the list when an item is not an Object / a Light
    static PyScene from(Scene scene);
};

// A (H, W, 4) uint8 array over the image's own pixels: the array's base owns the Image.
py::array imageArray(std::unique_ptr<Image> image);
// A (H, W, 4) float32 array over the float image's values, owning it likewise.
py::array floatImageArray(std::unique_ptr<FloatImage> image);
// An (H, W, 3|4) uint8 array → a phong::Image (alpha 255 where there are 3 channels).
Image imageFromArray(const char* what, const py::handle& array);

// "(H, W, C)": an array's shape as numpy prints it, for messages.
std::string shapeText(const py::array& a);
// TypeError naming `what` unless `a` is C-contiguous (strided views are refused, not copied).
void requireContiguous(const std::string& what, const py::array& a);

// glm::mat4 ↔ a (4, 4) float32 array in row-major maths order: a[i, j] = m[j][i] (row i, column j).
py::array matrixArray(const glm::mat4& m);
glm::mat4 matrixFromArray(const char* what, const py::handle& array);

// `value` must be one of `names`: its index; otherwise usageError "what: expected a|b|c, got 'x'".
int parseChoice(const char* what, const std::string& value, std::initializer_list<const char*> names);

// Colours are finite and ≥ 0; directions finite and not zero (DESIGN.md §2): usageError otherwise.
glm::vec3 checkColour(const char* what, glm::vec3 c);
glm::vec3 checkDirection(const char* what, glm::vec3 d);
glm::vec3 checkFinite(const char* what, glm::vec3 p);

// RenderOptions from render()'s keyword arguments, checked (usageError naming the argument).
RenderOptions renderOptions(int width, int height, const std::string& shading, const std::string& specular,
                            const std::string& cull, bool twoSided, int threads);

void bindErrors(py::module_& m);
void bindMesh(py::module_& m);   // Mesh, Texture
void bindScene(py::module_& m);  // Material, Light, Camera, Object, Scene, load, builtin
void bindRender(py::module_& m); // Renderer, probe, aov_names, read_image, write_png

} // namespace phong::python
