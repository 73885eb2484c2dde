// phong._phong: the compiled half of `import phong` (python/phong/__init__.py re-exports it).
// Consumes the public C++ API; produces its Python classes and functions, one file per area.
#include "bindings.hpp"

#include <phong/version.hpp>

PYBIND11_MODULE(_phong, m) {
    m.doc() = "phong's C++ library: meshes, scenes, renderers (soft, gl) and per-term images. "
              "Use it through `import phong`.";
    m.attr("__version__") = phong::kVersion;
    phong::python::bindErrors(m);
    phong::python::bindMesh(m);
    phong::python::bindScene(m);
    phong::python::bindRender(m);
}
