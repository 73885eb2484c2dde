// phong.Material, Light, Camera, Object, Scene and the loaders phong.load / phong.builtin: the
// C++ structs of include/phong/ with Python names. Vectors are tuples, matrices (4, 4) arrays;
// every setter checks what DESIGN.md §2 requires (colours >= 0, shininess > 0, directions not
// zero) and raises phong.UsageError naming the attribute.
#include "bindings.hpp"

#include <phong/error.hpp>
#include <phong/load.hpp>

#include <cmath>
#include <type_traits>

namespace phong::python {

namespace {

// kc, kl, kq >= 0 and not all zero (a zero sum would divide by zero).
glm::vec3 checkAttenuation(const char* what, glm::vec3 k) {
    checkColour(what, k);
    if (k == glm::vec3(0.0f)) throw usageError(std::string(what) + ": expected kc,kl,kq not all 0");
    return k;
}

// A property of T of type glm::vec3, checked by `check` on every assignment.
template <class T, class Check>
void vec3Property(py::class_<T>& c, const char* name, glm::vec3 T::*member, Check check, const char* doc) {
    std::string what = std::string(c.attr("__name__").template cast<std::string>()) + "." + name;
    c.def_property(
        name, [member](const T& self) { return self.*member; },
        [member, check, what](T& self, glm::vec3 v) { self.*member = check(what.c_str(), v); }, doc);
}

void bindMaterial(py::module_& m) {
    py::class_<Material> c(m, "Material", R"(The chapter's m-colours and shininess: md (diffuse × the colour
map's texel), ms, ma, me and sh. Colours are (r, g, b) >= 0; shininess > 0.)");
    c.def(py::init([](glm::vec3 diffuse, glm::vec3 specular, glm::vec3 ambient, glm::vec3 emissive, float shininess,
                      std::shared_ptr<Texture> diffuseMap, std::shared_ptr<Texture> specularMap,
                      std::shared_ptr<Texture> emissiveMap) {
              Material mat;
              mat.diffuse = checkColour("Material.diffuse", diffuse);
              mat.specular = checkColour("Material.specular", specular);
              mat.ambient = checkColour("Material.ambient", ambient);
              mat.emissive = checkColour("Material.emissive", emissive);
              if (!(shininess > 0.0f) || !std::isfinite(shininess))
                  throw usageError("Material.shininess: expected a number > 0");
              mat.shininess = shininess;
              mat.diffuseMap = diffuseMap, mat.specularMap = specularMap, mat.emissiveMap = emissiveMap;
              return mat;
          }),
          py::arg("diffuse") = glm::vec3(1.0f), py::arg("specular") = glm::vec3(1.0f),
          py::arg("ambient") = glm::vec3(0.2f), py::arg("emissive") = glm::vec3(0.0f), py::arg("shininess") = 3.0f,
          py::arg("diffuse_map") = nullptr, py::arg("specular_map") = nullptr, py::arg("emissive_map") = nullptr);
    vec3Property(c, "diffuse", &Material::diffuse, checkColour,
                 "md factor (MTL Kd), multiplies the colour map's texel");
    vec3Property(c, "specular", &Material::specular, checkColour, "ms (MTL Ks)");
    vec3Property(c, "ambient", &Material::ambient, checkColour, "ma (MTL Ka)");
    vec3Property(c, "emissive", &Material::emissive, checkColour, "me (MTL Ke)");
    c.def_property(
        "shininess", [](const Material& s) { return s.shininess; },
        [](Material& s, float sh) {
            if (!(sh > 0.0f) || !std::isfinite(sh)) throw usageError("Material.shininess: expected a number > 0");
            s.shininess = sh;
        },
        "sh, the specular exponent (> 0)");
    // The maps: phong.Texture or None (None: white for the colour map, 1 for the others).
    auto map = [&c](const char* name, std::shared_ptr<const Texture> Material::*member, const char* doc) {
        c.def_property(
            name, [member](const Material& s) { return std::const_pointer_cast<Texture>(s.*member); },
            [member](Material& s, std::shared_ptr<Texture> t) { s.*member = std::move(t); }, doc);
    };
    map("diffuse_map", &Material::diffuseMap, "md's colour map (phong.Texture) or None for white");
    map("specular_map", &Material::specularMap, "ms's grey map (its red channel) or None");
    map("emissive_map", &Material::emissiveMap, "me's map or None");
}

void bindLight(py::module_& m) {
    py::class_<Light> c(m, "Light", R"(A light: the chapter's s-colours (sd, ss, sa) and where it is.
Make one with Light.directional(), Light.point() or Light.spot().)");
    c.def(py::init<>(), "The chapter's sun: directional from (1, 1, 1).");
    c.def_static(
        "directional",
        [](glm::vec3 direction, glm::vec3 diffuse, glm::vec3 specular, glm::vec3 ambient) {
            Light l;
            l.direction = checkDirection("Light.direction", direction);
            l.diffuse = checkColour("Light.diffuse", diffuse), l.specular = checkColour("Light.specular", specular);
            l.ambient = checkColour("Light.ambient", ambient);
            return l;
        },
        py::arg("direction") = glm::vec3(1.0f), py::arg("diffuse") = glm::vec3(0.9f),
        py::arg("specular") = glm::vec3(1.0f), py::arg("ambient") = glm::vec3(0.2f),
        "A light at infinity; direction points *to* the light (l = normalize(direction)).");
    c.def_static(
        "point",
        [](glm::vec3 position, glm::vec3 diffuse, glm::vec3 specular, glm::vec3 ambient, glm::vec3 attenuation) {
            Light l;
            l.type = LightType::Point;
            l.position = checkFinite("Light.position", position);
            l.diffuse = checkColour("Light.diffuse", diffuse), l.specular = checkColour("Light.specular", specular);
            l.ambient = checkColour("Light.ambient", ambient);
            l.attenuation = checkAttenuation("Light.attenuation", attenuation);
            return l;
        },
        py::arg("position"), py::arg("diffuse") = glm::vec3(0.9f), py::arg("specular") = glm::vec3(1.0f),
        py::arg("ambient") = glm::vec3(0.2f), py::arg("attenuation") = glm::vec3(1.0f, 0.0f, 0.0f),
        "A point light; attenuation (kc, kl, kq) scales diffuse and specular by 1/(kc + kl d + kq d^2).");
    c.def_static(
        "spot",
        [](glm::vec3 position, glm::vec3 direction, float inner, float outer, glm::vec3 diffuse, glm::vec3 specular,
           glm::vec3 ambient, glm::vec3 attenuation) {
            if (!(inner > 0.0f && inner < outer && outer < 90.0f))
                throw usageError("Light.spot: expected 0 < inner < outer < 90 (half-angles in degrees)");
            Light l;
            l.type = LightType::Spot;
            l.position = checkFinite("Light.position", position);
            l.spotDirection = checkDirection("Light.spot_direction", direction);
            l.cosInner = std::cos(glm::radians(inner)), l.cosOuter = std::cos(glm::radians(outer));
            l.diffuse = checkColour("Light.diffuse", diffuse), l.specular = checkColour("Light.specular", specular);
            l.ambient = checkColour("Light.ambient", ambient);
            l.attenuation = checkAttenuation("Light.attenuation", attenuation);
            return l;
        },
        py::arg("position"), py::arg("direction") = glm::vec3(0.0f, -1.0f, 0.0f), py::arg("inner") = 20.0f,
        py::arg("outer") = 30.0f, py::arg("diffuse") = glm::vec3(0.9f), py::arg("specular") = glm::vec3(1.0f),
        py::arg("ambient") = glm::vec3(0.2f), py::arg("attenuation") = glm::vec3(1.0f, 0.0f, 0.0f),
        "A point light in a cone: full inside `inner`, none outside `outer` (half-angles in degrees, as "
        "`--light spot:cone=inner,outer`), smoothstep between.");
    c.def_property(
        "type",
        [](const Light& l) {
            return std::string(l.type == LightType::Directional ? "directional"
                               : l.type == LightType::Point     ? "point"
                                                                : "spot");
        },
        [](Light& l, const std::string& t) {
            l.type = LightType(parseChoice("Light.type", t, {"directional", "point", "spot"}));
        },
        "directional|point|spot");
    vec3Property(c, "direction", &Light::direction, checkDirection, "directional: the direction *to* the light");
    vec3Property(c, "position", &Light::position, checkFinite, "point, spot: world-space position");
    vec3Property(c, "diffuse", &Light::diffuse, checkColour, "sd");
    vec3Property(c, "specular", &Light::specular, checkColour, "ss");
    vec3Property(c, "ambient", &Light::ambient, checkColour, "sa");
    vec3Property(c, "attenuation", &Light::attenuation, checkAttenuation, "(kc, kl, kq) of point and spot lights");
    vec3Property(c, "spot_direction", &Light::spotDirection, checkDirection, "spot: the direction the light shines");
    c.def_readwrite("cos_inner", &Light::cosInner, "spot: cosine of the full-intensity half-angle");
    c.def_readwrite("cos_outer", &Light::cosOuter, "spot: cosine of the cut-off half-angle");
    c.def("__repr__",
          [](const Light& l) { return "<phong.Light " + py::str(py::cast(l).attr("type")).cast<std::string>() + ">"; });
}

void bindCamera(py::module_& m) {
    py::class_<Camera> c(m, "Camera", R"(glm::lookAt(eye, at, up) and glm::perspective(fovy, aspect, near, far),
fovy vertical in degrees; the chapter's sample camera by default. Checked when rendering:
eye != at, up not parallel to the view, 0 < fovy < 180, 0 < near < far.)");
    c.def(py::init([](glm::vec3 eye, glm::vec3 at, glm::vec3 up, float fovy, float near, float far) {
              return Camera{checkFinite("Camera.eye", eye),
                            checkFinite("Camera.at", at),
                            checkDirection("Camera.up", up),
                            fovy,
                            near,
                            far};
          }),
          py::arg("eye") = glm::vec3(30.0f), py::arg("at") = glm::vec3(0.0f),
          py::arg("up") = glm::vec3(0.0f, 1.0f, 0.0f), py::arg("fovy") = 60.0f, py::arg("near") = 5.0f,
          py::arg("far") = 300.0f);
    vec3Property(c, "eye", &Camera::eye, checkFinite, "EYE, the camera's position");
    vec3Property(c, "at", &Camera::at, checkFinite, "the point looked at");
    vec3Property(c, "up", &Camera::up, checkDirection, "the up vector");
    c.def_readwrite("fovy", &Camera::fovy, "vertical field of view, degrees");
    c.def_readwrite("near", &Camera::near);
    c.def_readwrite("far", &Camera::far);
    c.def(
        "view", [](const Camera& s) { return matrixArray(s.view()); },
        "viewMat as a (4, 4) array (row-major maths order)");
    c.def(
        "projection", [](const Camera& s, float aspect) { return matrixArray(s.projection(aspect)); },
        py::arg("aspect"), "projMat for aspect = width / height as a (4, 4) array");
}

template <class T> void checkItems(const char* what, const py::list& items) {
    for (py::handle item : items)
        if (!py::isinstance<T>(item))
            throw py::type_error(std::string(what) + ": expected phong." +
                                 (std::is_same_v<T, Object> ? "Object" : "Light") + " items, got " +
                                 std::string(py::str(py::type::of(item).attr("__name__"))));
}

// A new list of copies of the items (the meshes and textures shared).
template <class T> py::list copies(const py::list& items) {
    py::list out;
    for (py::handle item : items) out.append(py::cast(item.cast<T>()));
    return out;
}

void bindObjectAndScene(py::module_& m) {
    py::class_<Object>(m, "Object", "One thing to draw: a mesh, its material and its world matrix.")
        .def(py::init([](std::shared_ptr<Mesh> mesh, const Material& material, const py::object& world) {
                 if (!mesh) throw usageError("Object: expected a phong.Mesh");
                 Object o{mesh, material, world.is_none() ? glm::mat4(1.0f) : matrixFromArray("Object.world", world)};
                 return o;
             }),
             py::arg("mesh"), py::arg("material") = Material{}, py::arg("world") = py::none())
        .def_property(
            "mesh", [](const Object& o) { return std::const_pointer_cast<Mesh>(o.mesh); },
            [](Object& o, std::shared_ptr<Mesh> mesh) {
                if (!mesh) throw usageError("Object.mesh: expected a phong.Mesh");
                o.mesh = std::move(mesh);
            })
        .def_readwrite("material", &Object::material, "the object's Material (changed in place)")
        .def_property(
            "world", [](const Object& o) { return matrixArray(o.world); },
            [](Object& o, const py::handle& w) { o.world = matrixFromArray("Object.world", w); },
            "worldMat as a (4, 4) array, row-major maths order (world[:3, 3] is the translation)");

    py::class_<PyScene>(m, "Scene", R"(What one frame draws: objects (a list of phong.Object), lights (a list
of phong.Light), camera and the background colour (r, g, b, a). Every attribute, and every
item of the lists, can be changed between frames; renderers read the scene when they draw.)")
        .def(py::init(
                 [](const py::object& objects, const py::object& lights, const Camera& camera, glm::vec4 background) {
                     PyScene s;
                     if (!objects.is_none()) s.objects = py::list(objects);
                     s.lights = lights.is_none() ? py::list(py::make_tuple(Light{})) : py::list(lights);
                     checkItems<Object>("Scene.objects", s.objects);
                     checkItems<Light>("Scene.lights", s.lights);
                     s.camera = camera;
                     s.background = background;
                     return s;
                 }),
             py::arg("objects") = py::none(), py::arg("lights") = py::none(), py::arg("camera") = Camera{},
             py::arg("background") = glm::vec4(0.1f, 0.1f, 0.1f, 1.0f),
             "Scene(objects=None, lights=None, camera=Camera(), background=(0.1, 0.1, 0.1, 1)); lights=None: the sun.")
        .def_property(
            "objects", [](const PyScene& s) { return s.objects; },
            [](PyScene& s, const py::iterable& items) {
                py::list list(items);
                checkItems<Object>("Scene.objects", list);
                s.objects = list;
            },
            "the list of phong.Object to draw (append, remove, change them in place)")
        .def_property(
            "lights", [](const PyScene& s) { return s.lights; },
            [](PyScene& s, const py::iterable& items) {
                py::list list(items);
                checkItems<Light>("Scene.lights", list);
                s.lights = list;
            },
            "the list of phong.Light (at most 8)")
        .def_readwrite("camera", &PyScene::camera, "the Camera (changed in place)")
        .def_property(
            "background", [](const PyScene& s) { return s.background; },
            [](PyScene& s, glm::vec4 b) {
                checkColour("Scene.background", glm::vec3(b));
                s.background = b;
            },
            "the clear colour (r, g, b, a)")
        .def(
            "copy",
            [](const PyScene& s) {
                PyScene c = s;
                c.objects = copies<Object>(s.objects);
                c.lights = copies<Light>(s.lights);
                return c;
            },
            "A copy with its own objects and lights (the meshes and textures shared).")
        .def("__repr__", [](const PyScene& s) {
            return "<phong.Scene: " + std::to_string(s.objects.size()) + " objects, " +
                   std::to_string(s.lights.size()) + " lights>";
        });
}

} // namespace

Scene PyScene::frame() const {
    Scene s;
    checkItems<Object>("Scene.objects", objects);
    checkItems<Light>("Scene.lights", lights);
    for (py::handle item : objects) s.objects.push_back(item.cast<const Object&>());
    s.lights.clear();
    for (py::handle item : lights) s.lights.push_back(item.cast<const Light&>());
    s.camera = camera;
    s.background = background;
    return s;
}

PyScene PyScene::from(Scene scene) {
    PyScene s;
    for (Object& o : scene.objects) s.objects.append(py::cast(std::move(o)));
    for (Light& l : scene.lights) s.lights.append(py::cast(l));
    s.camera = scene.camera;
    s.background = scene.background;
    return s;
}

void bindScene(py::module_& m) {
    bindMaterial(m);
    bindLight(m);
    bindCamera(m);
    bindObjectAndScene(m);
    m.def(
        "load",
        [](const std::string& path, float aspect, bool allowAnyPath) {
            return PyScene::from(loadScene(path, aspect, allowAnyPath));
        },
        py::arg("path"), py::arg("aspect") = 4.0f / 3.0f, py::arg("allow_any_path") = false,
        R"(The Scene `phong render PATH` draws: PATH is an .obj, .gltf/.glb, scene .json file or
builtin:NAME[:LEVEL]. A mesh file is framed for `aspect` (width / height) and lit by the sun
(or its own glTF lights). Raises phong.InputError (with .file and .line) for a bad file.)");
    m.def(
        "builtin", [](const std::string& name, int level) { return PyScene::from(builtinScene(name, level)); },
        py::arg("name") = "teapot", py::arg("level") = 0,
        R"(A built-in as a Scene with the chapter's camera and the sun: "teapot" (level = segments
per patch side, default 16), "sphere" (rings, default 64), "cube", "plane"; level 0 = default.)");
}

} // namespace phong::python
