// Conversions between numpy and phong's types: images out as arrays that own phong's pixels
// (no copy), images and matrices in from arrays (checked), and the checks every setter shares.
#include "bindings.hpp"

#include <phong/error.hpp>
#include <phong/limits.hpp>

#include <cmath>

namespace phong::python {

namespace {

// The array's base is a capsule that deletes the image when numpy lets go of the array.
template <class T, class Pixels> py::array ownedArray(std::unique_ptr<T> image, Pixels* data) {
    py::capsule owner(image.get(), [](void* p) { delete static_cast<T*>(p); });
    T* raw = image.release(); // the capsule owns it from here on
    std::vector<py::ssize_t> shape = {raw->height, raw->width, 4};
    std::vector<py::ssize_t> strides = {py::ssize_t(sizeof(Pixels)) * raw->width * 4, 4 * sizeof(Pixels),
                                        sizeof(Pixels)};
    return py::array_t<Pixels>(shape, strides, data, owner);
}

} // namespace

std::string shapeText(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
}

py::array imageArray(std::unique_ptr<Image> image) {
    std::uint8_t* data = image->pixels.data();
    return ownedArray(std::move(image), data);
}

py::array floatImageArray(std::unique_ptr<FloatImage> image) {
    float* data = image->rgba.data();
    return ownedArray(std::move(image), data);
}

void requireContiguous(const std::string& what, const py::array& a) {
    // A strided view (a[:, ::2], a[::-1], Fortran order) is refused rather than copied behind
    // the caller's back: the arrays phong reads are C-contiguous, as the API promises.
    if (!(a.flags() & py::array::c_style))
        throw py::type_error(what + ": expected a C-contiguous array (numpy.ascontiguousarray(a) makes one)");
}

Image imageFromArray(const char* what, const py::handle& object) {
    py::array any = py::array::ensure(object);
    if (!any) throw py::type_error(std::string(what) + ": expected a numpy array of shape (H, W, 3|4)");
    if (any.dtype().kind() != 'u' || any.dtype().itemsize() != 1)
        throw py::type_error(std::string(what) + ": expected dtype uint8, got " + std::string(py::str(any.dtype())) +
                             " (convert with (a * 255).round().astype(numpy.uint8))");
    if (any.ndim() != 3 || (any.shape(2) != 3 && any.shape(2) != 4) || any.shape(0) < 1 || any.shape(1) < 1)
        throw usageError(std::string(what) + ": expected shape (H, W, 3) or (H, W, 4), got " + shapeText(any));
    // The readers' texture limit (16384 per side, 64 Mi texels), for arrays as for files.
    if (any.shape(0) > 16384 || any.shape(1) > 16384 || any.shape(0) * any.shape(1) > 64LL * 1024 * 1024)
        throw usageError(std::string(what) + ": " + shapeText(any) + " is over the texture limit of 16384 per side");
    requireContiguous(what, any);
    auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(any); // any strides
    auto view = a.unchecked<3>();
    Image image(int(a.shape(1)), int(a.shape(0)));
    const bool rgb = a.shape(2) == 3;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            std::uint8_t* p = image.at(x, y);
            for (int c = 0; c < 3; ++c) p[c] = view(y, x, c);
            p[3] = rgb ? 255 : view(y, x, 3);
        }
    return image;
}

py::array matrixArray(const glm::mat4& m) {
    py::array_t<float> a({4, 4});
    auto out = a.mutable_unchecked<2>();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) out(i, j) = m[j][i];
    return a;
}

glm::mat4 matrixFromArray(const char* what, const py::handle& object) {
    py::array any = py::array::ensure(object);
    if (!any || (any.dtype().kind() != 'f' && any.dtype().kind() != 'i' && any.dtype().kind() != 'u'))
        throw py::type_error(std::string(what) + ": expected a (4, 4) array of numbers");
    if (any.ndim() != 2 || any.shape(0) != 4 || any.shape(1) != 4)
        throw usageError(std::string(what) + ": expected shape (4, 4), got " + shapeText(any));
    auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(any);
    auto in = a.unchecked<2>();
    glm::mat4 m;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            if (!std::isfinite(in(i, j))) throw usageError(std::string(what) + ": expected finite numbers");
            m[j][i] = in(i, j);
        }
    return m;
}

int parseChoice(const char* what, const std::string& value, std::initializer_list<const char*> names) {
    int i = 0;
    std::string accepted;
    for (const char* name : names) {
        if (value == name) return i;
        accepted += (i++ ? "|" : "") + std::string(name);
    }
    throw usageError(std::string(what) + ": expected " + accepted + ", got '" + value + "'");
}

namespace {

std::string text(glm::vec3 v) {
    return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

glm::vec3 checkColour(const char* what, glm::vec3 c) {
    if (!finite(c) || c.x < 0.0f || c.y < 0.0f || c.z < 0.0f)
        throw usageError(std::string(what) + ": expected R,G,B finite and >= 0, got " + text(c));
    return c;
}

glm::vec3 checkDirection(const char* what, glm::vec3 d) {
    if (!finite(d) || glm::length(d) == 0.0f)
        throw usageError(std::string(what) + ": expected a finite, non-zero X,Y,Z, got " + text(d));
    return d;
}

glm::vec3 checkFinite(const char* what, glm::vec3 p) {
    if (!finite(p)) throw usageError(std::string(what) + ": expected finite X,Y,Z, got " + text(p));
    return p;
}

RenderOptions renderOptions(int width, int height, const std::string& shading, const std::string& specular,
                            const std::string& cull, bool twoSided, int threads) {
    RenderOptions o;
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
        throw usageError("width, height: expected 1..16384, got " + std::to_string(width) + "x" +
                         std::to_string(height));
    checkFramebufferSize("width, height", width, height);
    o.width = width;
    o.height = height;
    o.shading = Shading(parseChoice("shading", shading, {"fragment", "vertex", "none", "flat"}));
    o.specular = SpecularModel(parseChoice("specular", specular, {"phong", "blinn"}));
    o.cull = Cull(parseChoice("cull", cull, {"none", "back", "front"}));
    o.twoSided = twoSided;
    o.threads = threads;
    return o;
}

} // namespace phong::python
