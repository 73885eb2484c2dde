// Framing a loaded mesh from whatever camera options were given (see assets.hpp).
//
// Consumes: the objects (their vertices through their world matrices), a CameraRequest and
//           the image's aspect.
// Produces: a Camera whose missing parts are derived; usage errors naming the flag for a
//           request no camera can satisfy.
//
// All of it is double precision: a mesh at 1e30 has a squared extent of 1e60, past float's
// range, which used to make the view direction NaN (and the error blame --up). The result is
// rounded to float once, at the end.
#include "scene/assets.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phong {
namespace {

using glm::dvec3;

constexpr double kFill = 0.9;         // of the narrower side of the image the model spans
constexpr double kDepthMargin = 0.02; // near/far: this fraction of the depth range beyond the vertices
constexpr double kDefaultFovy = 60.0; // the chapter's

// The points framing looks at: every vertex in world space (the box alone would frame the
// box's corners, which a rotated or round model does not reach).
std::vector<dvec3> worldPoints(const std::vector<Object>& objects) {
    std::vector<dvec3> points;
    for (const Object& object : objects) {
        if (!object.mesh) continue;
        glm::dmat4 world(object.world);
        for (const glm::vec3& p : object.mesh->positions) points.push_back(dvec3(world * glm::dvec4(dvec3(p), 1.0)));
    }
    return points;
}

// Scales before normalizing, so that a vector of 1e30 is not infinite when squared.
dvec3 unit(dvec3 v) {
    double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    return m > 0.0 && std::isfinite(m) ? glm::normalize(v / m) : dvec3(0.0);
}

// (1,1,1) turned by the rotation that takes +y to `up`: the chapter's eye direction for a
// model whose up is not +y (a Z-up bust is seen from the side, not from below).
dvec3 defaultDirection(dvec3 up) {
    dvec3 d = glm::normalize(dvec3(1.0));
    dvec3 y(0.0, 1.0, 0.0);
    double c = glm::dot(y, up);
    if (c > 1.0 - 1e-12) return d;
    if (c < -1.0 + 1e-12) return {d.x, -d.y, -d.z}; // half a turn about x
    dvec3 axis = glm::cross(y, up);
    double s = glm::length(axis);
    axis /= s;
    // Rodrigues' rotation by the angle between +y and up.
    return d * c + glm::cross(axis, d) * s + axis * glm::dot(axis, d) * (1.0 - c);
}

struct Frame {
    dvec3 right, up, forward; // forward: from the eye toward at
};

Frame frameOf(dvec3 forward, dvec3 up) {
    Frame f;
    f.forward = forward;
    f.right = unit(glm::cross(forward, up));
    f.up = glm::cross(f.right, forward);
    return f;
}

// The distance from `at` along −forward at which every point lies inside kFill of the image.
double fittingDistance(const std::vector<dvec3>& points, dvec3 at, const Frame& f, double tanY, double tanX,
                       double radius) {
    double distance = 0.0;
    for (const dvec3& p : points) {
        dvec3 q = p - at;
        double x = glm::dot(q, f.right), y = glm::dot(q, f.up), z = glm::dot(q, f.forward);
        distance = std::max({distance, std::abs(x) / (kFill * tanX) - z, std::abs(y) / (kFill * tanY) - z,
                             radius * 0.05 - z}); // and the eye outside the model
    }
    return distance;
}

} // namespace

Camera frameObjects(const std::vector<Object>& objects, const CameraRequest& given, float aspect) {
    std::vector<dvec3> points = worldPoints(objects);
    dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const dvec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    if (points.empty()) lo = hi = dvec3(0.0);
    dvec3 centre = (lo + hi) * 0.5;
    double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    // A single point still needs a distance to be seen from: a size relative to where it is.
    double radius =
        std::max({extent * 0.5, 1e-3, 1e-5 * std::max({std::abs(centre.x), std::abs(centre.y), std::abs(centre.z)})});

    double fovy = given.fovy.value_or(kDefaultFovy);
    if (!(fovy > 0.0 && fovy < 180.0)) throw usageError("--fovy: expected degrees in (0,180)");
    dvec3 up = unit(dvec3(given.up.value_or(glm::vec3(0.0f, 1.0f, 0.0f))));
    if (up == dvec3(0.0)) throw usageError("--up: must not be zero");
    dvec3 at = given.at ? dvec3(*given.at) : centre;
    dvec3 eye;
    if (given.eye) {
        eye = dvec3(*given.eye);
        if (eye == at)
            throw usageError(given.at ? "--eye: must differ from --at"
                                      : "--eye: must differ from the model's centre (give --at)");
    } else {
        dvec3 direction = defaultDirection(up);
        Frame f = frameOf(-direction, up);
        double tanY = std::tan(glm::radians(fovy) * 0.5);
        eye = at + direction * fittingDistance(points, at, f, tanY, tanY * double(aspect), radius);
    }
    Frame f = frameOf(unit(at - eye), up);
    if (f.right == dvec3(0.0) || glm::length(glm::cross(f.forward, up)) < 1e-6)
        throw usageError(given.up ? "--up: must not be parallel to the view direction (--at minus --eye)"
                                  : "--up: the default +y is parallel to the view direction; give --up");

    // Depths of the vertices seen from the eye, for the clip planes not given.
    double zMin = std::numeric_limits<double>::max(), zMax = 0.0;
    for (const dvec3& p : points) {
        double z = glm::dot(p - eye, f.forward);
        zMin = std::min(zMin, z), zMax = std::max(zMax, z);
    }
    double margin = std::max(kDepthMargin * (zMax - std::min(zMin, zMax)), radius * 1e-3);
    double far = given.far ? double(*given.far) : std::max(zMax + margin, given.near ? double(*given.near) * 2.0 : 0.0);
    if (far <= 0.0) far = radius * 4.0; // the model is behind the eye: anything sensible
    // The eye inside the model (zMin ≤ 0): near as small as depth precision allows.
    double near = given.near ? double(*given.near) : zMin - margin > 0.0 ? zMin - margin : far * 1e-4;
    if (!given.near && near >= far) near = far * 1e-4;
    if (!(near > 0.0)) throw usageError("--near: expected a distance > 0");
    if (!(far > near))
        throw usageError(given.far ? "--far: expected a distance > --near"
                                   : "--near: expected a distance < the model's far side");

    Camera c;
    c.eye = glm::vec3(eye);
    c.at = glm::vec3(at);
    c.up = glm::vec3(given.up.value_or(glm::vec3(0.0f, 1.0f, 0.0f)));
    c.fovy = float(fovy);
    c.near = float(near);
    c.far = float(far);
    return c;
}

Light framedSun(const Camera& camera) {
    dvec3 toEye = unit(dvec3(camera.eye) - dvec3(camera.at));
    Frame f = frameOf(-toEye, unit(dvec3(camera.up)));
    Light sun;
    // Up by 0.4 and right by 0.2 of the eye's distance: a box seen along (1,1,1) gets n·l of
    // about 0.51, 0.83 and 0.25 on its three faces instead of 0.58 on each, and a face turned
    // to the eye is still lit.
    sun.direction = glm::vec3(unit(toEye + 0.4 * f.up + 0.2 * f.right));
    return sun;
}

} // namespace phong
