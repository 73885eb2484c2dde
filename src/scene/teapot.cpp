// makeTeapot: consumes Newell's 32 bicubic Bézier patches (teapot_patches.hpp) and produces
// the chapter's teapot mesh: each patch evaluated on a level×level grid in Bernstein form,
// normals from the patch derivatives, turned to y up, ×5, centred on its bounding box, with
// the patch borders welded so that neither cracks nor creases show at the seams.
#include "scene/teapot.hpp"

#include "scene/weld.hpp"

#include <phong/error.hpp>
#include <phong/mesh.hpp>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <string>

namespace phong {
namespace {

using glm::dvec3;

constexpr double kScale = 5.0; // Newell's teapot is 3.15 units tall; the chapter's is 15.75

// The four cubic Bernstein polynomials at t, and their derivatives.
struct Bernstein {
    std::array<double, 4> b;
    std::array<double, 4> db;
};

Bernstein bernstein(double t) {
    const double s = 1.0 - t;
    return {{s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t},
            {-3.0 * s * s, 3.0 * s * (s - 2.0 * t), 3.0 * t * (2.0 * s - t), 3.0 * t * t}};
}

struct SurfacePoint {
    dvec3 p;    // P(u, v)
    dvec3 dPdu; // along a row: around the pot
    dvec3 dPdv; // across rows: down the profile
};

SurfacePoint evaluate(const teapot_data::PatchIndices& patch, double u, double v) {
    const Bernstein bu = bernstein(u);
    const Bernstein bv = bernstein(v);
    SurfacePoint s{dvec3(0.0), dvec3(0.0), dvec3(0.0)};
    for (std::size_t row = 0; row < 4; ++row) {
        for (std::size_t col = 0; col < 4; ++col) {
            const teapot_data::Point& c = teapot_data::kPoints[std::size_t(patch[row * 4 + col])];
            const dvec3 cp(c.x, c.y, c.z);
            s.p += bv.b[row] * bu.b[col] * cp;
            s.dPdu += bv.b[row] * bu.db[col] * cp;
            s.dPdv += bv.db[row] * bu.b[col] * cp;
        }
    }
    return s;
}

// cross(dP/du, dP/dv), which points out of the teapot for Newell's patch order. At the poles
// (knob top, bottom centre) a whole row of control points is one point, so dP/du vanishes
// there; the normal is then taken a small step inside the patch, where the surface is regular
// and, both poles being flat, the normal is the same.
dvec3 outwardNormal(const teapot_data::PatchIndices& patch, double u, double v) {
    constexpr double kDegenerate = 1e-12; // |cross| of unit-scale derivatives; regular points are ≳ 1e-3
    constexpr double kStep = 1e-4;        // parameter step toward the patch centre
    SurfacePoint s = evaluate(patch, u, v);
    dvec3 n = glm::cross(s.dPdu, s.dPdv);
    if (glm::length(n) < kDegenerate) {
        s = evaluate(patch, u < 0.5 ? u + kStep : u - kStep, v < 0.5 ? v + kStep : v - kStep);
        n = glm::cross(s.dPdu, s.dPdv);
    }
    return glm::normalize(n);
}

// Newell's frame is z up; phong's is y up: (x, y, z) → (x, z, −y), a proper rotation, so the
// winding and the outward normals survive it.
glm::vec3 toYUp(dvec3 p) { return glm::vec3(float(p.x), float(p.z), float(-p.y)); }

void appendPatch(Mesh& mesh, const teapot_data::PatchIndices& patch, int level) {
    const auto first = std::uint32_t(mesh.positions.size());
    for (int row = 0; row <= level; ++row) {
        for (int col = 0; col <= level; ++col) {
            const double u = double(col) / level;
            const double v = double(row) / level;
            mesh.positions.push_back(toYUp(kScale * evaluate(patch, u, v).p));
            mesh.normals.push_back(glm::normalize(toYUp(outwardNormal(patch, u, v))));
            mesh.uvs.emplace_back(float(u), float(v));
        }
    }
    // Quad (row, col) → two triangles wound like (dP/du, dP/dv): counter-clockwise from outside.
    const auto stride = std::uint32_t(level + 1);
    for (std::uint32_t row = 0; row < std::uint32_t(level); ++row) {
        for (std::uint32_t col = 0; col < std::uint32_t(level); ++col) {
            const std::uint32_t a = first + row * stride + col;
            const std::uint32_t b = a + 1;          // next u
            const std::uint32_t c = a + stride + 1; // next u, next v
            const std::uint32_t d = a + stride;     // next v
            mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
        }
    }
}

void centreOnBounds(Mesh& mesh) {
    const glm::vec3 centre = bounds(mesh).centre();
    for (glm::vec3& p : mesh.positions) p -= centre;
}

// Every vertex on a patch's border: the only ones another patch can share.
std::vector<std::uint32_t> borderVertices(int level) {
    std::vector<std::uint32_t> border;
    for (int patch = 0; patch < kTeapotPatchCount; ++patch)
        for (int row = 0; row <= level; ++row)
            for (int col = 0; col <= level; ++col)
                if (row == 0 || row == level || col == 0 || col == level)
                    border.push_back(std::uint32_t(teapotVertex(level, patch, row, col)));
    return border;
}

} // namespace

Mesh makeTeapot(int level) {
    if (level < 1 || level > kTeapotMaxLevel)
        throw usageError("teapot tessellation level " + std::to_string(level) + ": must be 1.." +
                         std::to_string(kTeapotMaxLevel));
    Mesh mesh;
    mesh.name = "builtin:teapot";
    const std::size_t vertices = kTeapotPatchCount * teapotVerticesPerPatch(level);
    mesh.positions.reserve(vertices);
    mesh.normals.reserve(vertices);
    mesh.uvs.reserve(vertices);
    mesh.indices.reserve(std::size_t(kTeapotPatchCount) * std::size_t(level) * std::size_t(level) * 6);
    for (const teapot_data::PatchIndices& patch : teapot_data::kPatches) appendPatch(mesh, patch, level);

    centreOnBounds(mesh);
    // After centring, so that the snapped positions are the final ones and stay bit-identical.
    weldCoincidentVertices(mesh, borderVertices(level));
    return mesh;
}

} // namespace phong
