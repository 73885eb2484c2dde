// phong.Renderer (a back end kept across frames), phong.probe and the image files. Frames come
// back as numpy arrays over phong's own Image (no copy). The GIL is released while a frame is
// drawn, so Python threads render in parallel on separate Renderers; one Renderer used by
// several threads draws their frames one at a time. A gl Renderer does all its GL work on a
// thread of its own (render_thread.hpp), so any Python thread may create it and draw with it.
#include "bindings.hpp"
#include "render_thread.hpp"

#include <phong/aov.hpp>
#include <phong/backend.hpp>
#include <phong/error.hpp>
#include <phong/load.hpp>

#include <chrono>
#include <mutex>

namespace phong::python {

namespace {

struct PyRenderer {
    std::unique_ptr<RenderThread> thread; // gl: the thread its context lives on; null for soft
    std::unique_ptr<Renderer> renderer;
    std::string backend;
    int threads = 0;
    double lastRenderMs = 0.0; // the back end's render() of the last frame alone (bench/python_bench.py)
    std::mutex drawing;        // held (without the GIL) while a frame is drawn

    ~PyRenderer() { close(); }
    Renderer& get() {
        if (!renderer) throw usageError("Renderer: closed");
        return *renderer;
    }
    // Runs `f` where the renderer lives: its own thread for gl, the caller's for soft.
    template <class F> auto call(F f) -> decltype(f()) { return thread ? thread->run(std::move(f)) : f(); }
    void close() {
        if (thread) thread->run([this] { renderer.reset(); }); // GL objects go with their context current
        renderer.reset();
        thread.reset();
    }
};

std::unique_ptr<PyRenderer> makePyRenderer(const std::string& backend, int threads) {
    if (threads < 0 || threads > 1024) throw usageError("threads: expected 0 (all cores) to 1024");
    auto r = std::make_unique<PyRenderer>();
    r->threads = threads;
    py::gil_scoped_release released; // making a GL context takes a while
    if (backend == "soft") {
        r->renderer = makeRenderer(backend);
    } else {
        r->thread = std::make_unique<RenderThread>();
        r->renderer = r->thread->run([&backend] { return makeRenderer(backend); });
    }
    r->backend = r->renderer->description().rfind("gl", 0) == 0 ? "gl" : "soft";
    if (r->backend == "soft") r->thread.reset(); // auto chose soft: no context to keep on a thread
    return r;
}

// The options every drawing call takes, in one place (render, aovs, probe).
#define PHONG_RENDER_ARGS                                                                                              \
    py::arg("width") = 800, py::arg("height") = 600, py::kw_only(), py::arg("shading") = "fragment",                   \
    py::arg("specular") = "phong", py::arg("cull") = "none", py::arg("two_sided") = false

py::array render(PyRenderer& self, const PyScene& scene, int width, int height, const std::string& shading,
                 const std::string& specular, const std::string& cull, bool twoSided) {
    RenderOptions options = renderOptions(width, height, shading, specular, cull, twoSided, self.threads);
    Scene frame = scene.frame(); // a copy: other Python threads may change `scene` while it is drawn
    auto image = std::make_unique<Image>();
    {
        py::gil_scoped_release released;
        // The new frame's memory is the module's cost, not the back end's: allocated here, outside
        // last_render_ms (render() keeps storage of the right size, as phong bench's loop does).
        image->resize(options.width, options.height);
        std::lock_guard<std::mutex> lock(self.drawing);
        Renderer& renderer = self.get(); // under the lock: another thread may have closed it
        self.call([&] {
            auto start = std::chrono::steady_clock::now();
            renderer.render(frame, options, *image);
            self.lastRenderMs =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        });
    }
    return imageArray(std::move(image));
}

py::dict aovs(PyRenderer& self, const PyScene& scene, const std::vector<std::string>& names, int width, int height,
              const std::string& shading, const std::string& specular, const std::string& cull, bool twoSided) {
    RenderOptions options = renderOptions(width, height, shading, specular, cull, twoSided, self.threads);
    Scene frame = scene.frame();
    std::vector<FloatImage> images;
    {
        py::gil_scoped_release released;
        std::lock_guard<std::mutex> lock(self.drawing);
        Renderer& renderer = self.get();
        images = self.call([&] { return renderAovs(renderer, frame, options, names); });
    }
    py::dict out;
    for (std::size_t i = 0; i < images.size(); ++i)
        out[py::str(names[i])] = floatImageArray(std::make_unique<FloatImage>(std::move(images[i])));
    return out;
}

const char* kRenderDoc = R"(Draw one frame of `scene`; returns an (height, width, 4) uint8 RGBA array,
top row first, that owns the frame's memory (phong's pixels, not a copy).

shading: fragment (the chapter's per-fragment lighting) | vertex | none | flat
specular: phong (max(r.v, 0)^sh) | blinn (max(n.h, 0)^sh)
cull: none | back | front;  two_sided: flip back faces' normals toward the viewer.
The same scene and options give the bytes `phong render` writes. The GIL is released while
drawing. Raises phong.UsageError for bad options or a bad camera, phong.BackendError when the
back end fails.)";

const char* kAovsDoc = R"(The per-term images of `phong render --aov`: a dict name -> (height, width, 4)
float32 array (alpha 1 where a triangle covers the pixel). names: any of phong.aov_names():
diffuse specular ambient emissive (summed over the lights), normal view reflect (unit vectors),
ndotl rdotv (in every channel), depth ((w - near) / (far - near)), uv. Drawn by this renderer's
back end, so that diffuse + specular + ambient + emissive recombine into its colour.)";

void bindRenderer(py::module_& m) {
    py::class_<PyRenderer>(m, "Renderer", R"(A back end, kept across frames: its threads, GL context,
compiled programs and uploaded meshes and textures are reused, so a loop of frames allocates
only the images it returns.

Renderer(backend="auto", threads=0): backend soft | gl | auto (gl on a hardware GPU, else the
soft CPU pipeline, which beats llvmpipe); threads: the soft back end's threads, 0 = every core.
Raises phong.BackendError when "gl" cannot be had. Use it as a context manager, or call
close(), to free the GL context early.)")
        .def(py::init(&makePyRenderer), py::arg("backend") = "auto", py::arg("threads") = 0)
        .def("render", &render, py::arg("scene"), PHONG_RENDER_ARGS, kRenderDoc)
        .def("aovs", &aovs, py::arg("scene"), py::arg("names"), PHONG_RENDER_ARGS, kAovsDoc)
        .def_property_readonly(
            "backend", [](const PyRenderer& r) { return r.backend; }, "gl or soft: what auto chose")
        .def_property_readonly("threads", [](const PyRenderer& r) { return r.threads; })
        .def_property_readonly(
            "last_render_ms", [](const PyRenderer& r) { return r.lastRenderMs; },
            "milliseconds the back end's C++ render() took for the last frame of render(), "
            "without the module's own work (for measuring the module's overhead)")
        .def_property_readonly(
            "description", [](PyRenderer& r) { return r.get().description(); },
            "\"gl: <GL_RENDERER>\" or \"soft: <SIMD>, N threads\"")
        .def(
            "close",
            [](PyRenderer& r) {
                py::gil_scoped_release released;
                std::lock_guard<std::mutex> lock(r.drawing);
                r.close();
            },
            "Free the back end now (its GL context, threads); the Renderer cannot draw afterwards.")
        .def("__enter__", [](py::object self) { return self; })
        .def("__exit__",
             [](PyRenderer& r, py::args) {
                 py::gil_scoped_release released;
                 std::lock_guard<std::mutex> lock(r.drawing);
                 r.close();
             })
        .def("__repr__", [](PyRenderer& r) {
            return "<phong.Renderer " + (r.renderer ? r.renderer->description() : std::string("closed")) + ">";
        });
}

} // namespace

void bindRender(py::module_& m) {
    bindRenderer(m);
    m.def(
        "_probe_json",
        [](const PyScene& scene, int x, int y, int width, int height, const std::string& shading,
           const std::string& specular, const std::string& cull, bool twoSided) {
            RenderOptions options = renderOptions(width, height, shading, specular, cull, twoSided, 1);
            Scene frame = scene.frame();
            py::gil_scoped_release released;
            return probeJson(frame, options, x, y);
        },
        py::arg("scene"), py::arg("x"), py::arg("y"), PHONG_RENDER_ARGS, "phong.probe's JSON text (use phong.probe).");
    m.def("aov_names", &aovNames, "The names renderer.aovs() accepts.");
    m.def(
        "read_image", [](const std::string& path) { return imageArray(std::make_unique<Image>(readImage(path))); },
        py::arg("path"), "A PNG, JPEG, TGA, BMP or WebP file as an (H, W, 4) uint8 array (phong.InputError for a bad file).");
    m.def(
        "write_png",
        [](const py::handle& array, const std::string& path) {
            Image image = imageFromArray("write_png: array", array);
            py::gil_scoped_release released;
            writePng(image, path);
        },
        py::arg("array"), py::arg("path"),
        "Write an (H, W, 3|4) uint8 array as a PNG, atomically (temporary file + rename), as `phong render` does.");
}

} // namespace phong::python
