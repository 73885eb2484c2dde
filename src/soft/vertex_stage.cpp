// Vertex stage: phong.vert line by line, in float, with GLSL's order of operations.
#include "soft/vertex_stage.hpp"

#include "soft/clipper.hpp"        // finite
#include "soft/fragment_stage.hpp" // avx2Available

#include "shading/faces.hpp"
#include "shading/phong.hpp"

#include <phong/error.hpp>

#include <cmath>

namespace phong::soft {

namespace {

// GLSL's mat4 * vec4 as Mesa lowers it (lower_mat_op_to_vec): a left fold
// ((c0·x + c1·y) + c2·z) + c3·w — glm's operator* adds pairwise, which rounds differently.
inline __attribute__((always_inline)) glm::vec4 mul(const glm::mat4& m, glm::vec4 v) {
    glm::vec4 r = m[0] * v.x;
    r = r + m[1] * v.y;
    r = r + m[2] * v.z;
    return r + m[3] * v.w;
}

inline __attribute__((always_inline)) glm::vec3 mul(const glm::mat3& m, glm::vec3 v) {
    glm::vec3 r = m[0] * v.x;
    r = r + m[1] * v.y;
    return r + m[2] * v.z;
}

bool hostHasFma() {
    static const bool has = __builtin_cpu_supports("fma");
    return has;
}

// x·(1/w)·scale + translate, fused like llvm.fmuladd on an FMA host.
float viewportAxis(float coord, float oow, float scale, float translate, bool fused) {
    float ndc = coord * oow;
    return fused ? std::fma(ndc, scale, translate) : ndc * scale + translate;
}

glm::vec4 viewport(glm::vec4 clip, int width, int height, bool fused) {
    // st/mesa's viewport for an FBO: scale = translate = size/2, depth range [0, 1].
    float sx = float(width) * 0.5f, sy = float(height) * 0.5f;
    float oow = 1.0f / clip.w;
    return {viewportAxis(clip.x, oow, sx, sx, fused), viewportAxis(clip.y, oow, sy, sy, fused),
            viewportAxis(clip.z, oow, 0.5f, 0.5f, fused), oow};
}

// v_d, v_s (and the back pair). A vertex colour is md's factor, and md is not known per
// vertex (the colour map is per fragment): it multiplies d here, as phong.vert does.
void writeVertexLighting(const VertexUniforms& u, glm::vec3 normal, glm::vec3 view, glm::vec3 worldPos,
                         const glm::vec3* colour, float* out) {
    const Material& mat = *u.material;
    // Vertex lighting ignores the specular and emissive maps (they are per fragment).
    shading::SurfaceColours m{glm::vec3(1.0f), mat.specular, mat.ambient, mat.emissive, mat.shininess, u.blinn};
    glm::vec3 n = glm::normalize(normal);
    shading::VertexLighting front = shading::vertexLighting(n, view, worldPos, m, u.lights);
    if (colour) front.d = front.d * *colour;
    for (int i = 0; i < 3; ++i) {
        out[varying::d + i] = front.d[i];
        out[varying::s + i] = front.s[i];
    }
    if (!u.twoSided) return;
    shading::VertexLighting back = shading::vertexLighting(-n, view, worldPos, m, u.lights);
    if (colour) back.d = back.d * *colour;
    for (int i = 0; i < 3; ++i) {
        out[varying::dBack + i] = back.d[i];
        out[varying::sBack + i] = back.s[i];
    }
}

// v_colour = a_colour, apart from the other varyings so that the AVX2 loop stays as it is.
void writeColours(const Mesh& mesh, std::size_t begin, std::size_t end, VertexBuffer& out) {
    for (std::size_t i = begin; i < end; ++i) {
        float* v = out.varyingsOf(i) + varying::colour;
        v[0] = mesh.colours[i].r, v[1] = mesh.colours[i].g, v[2] = mesh.colours[i].b;
    }
}

} // namespace

VertexUniforms vertexUniforms(const Object& object, const Scene& scene, const RenderOptions& options) {
    VertexUniforms u;
    u.worldMat = object.world;
    u.viewMat = scene.camera.view();
    u.projMat = scene.camera.projection(float(options.width) / float(options.height));
    u.normalMat = glm::transpose(glm::inverse(glm::mat3(object.world)));
    u.eyePos = scene.camera.eye;
    u.width = options.width;
    u.height = options.height;
    u.shading = options.shading;
    u.twoSided = shading::litTwoSided(object.material, options);
    u.colours = object.mesh && shading::hasVertexColours(*object.mesh, "soft");
    u.blinn = options.specular == SpecularModel::Blinn;
    u.material = &object.material;
    u.lights = scene.lights;
    return u;
}

int varyingStride(Shading shading, bool twoSided) {
    if (shading != Shading::Vertex) return varying::uv + 2;
    return twoSided ? varying::max : varying::dBack;
}

static_assert(varying::colour == varying::uv + 2, "v_colour follows v_texCoord where v_d is not");

int varyingStride(const VertexUniforms& u) {
    const int stride = varyingStride(u.shading, u.twoSided);
    return u.colours && u.shading != Shading::Vertex ? stride + 3 : stride;
}

std::uint32_t clipMask(glm::vec4 c) {
    // Plane order of draw_context.c: x ≤ w, x ≥ −w, y ≤ w, y ≥ −w, z ≥ −w, z ≤ w.
    return std::uint32_t(c.x > c.w) | std::uint32_t(-c.x > c.w) << 1 | std::uint32_t(c.y > c.w) << 2 |
           std::uint32_t(-c.y > c.w) << 3 | std::uint32_t(-c.z > c.w) << 4 | std::uint32_t(c.z > c.w) << 5 |
           (finite(c) ? 0u : kNonFinite);
}

glm::vec4 viewportTransform(glm::vec4 clip, int width, int height) { return viewport(clip, width, height, hostHasFma()); }

glm::vec4 viewportTransformUnfused(glm::vec4 clip, int width, int height) { return viewport(clip, width, height, false); }

void runVertexStage(const Mesh& mesh, const VertexUniforms& u, std::size_t begin, std::size_t end, VertexBuffer& out) {
    const bool hasUv = mesh.uvs.size() == mesh.positions.size();
    if (u.colours && u.shading != Shading::Vertex) writeColours(mesh, begin, end, out);
    if (u.shading != Shading::Vertex && avx2Available()) { // 8 at a time; the rest below
        const std::size_t whole = begin + (end - begin) / 8 * 8;
        runVertexStageAvx2(mesh, u, begin, whole, out);
        begin = whole;
    }
    for (std::size_t i = begin; i < end; ++i) {
        glm::vec4 worldPos = mul(u.worldMat, glm::vec4(mesh.positions[i], 1.0f));
        glm::vec4 glPosition = mul(u.projMat, mul(u.viewMat, worldPos));
        glm::vec3 normal = mul(u.normalMat, mesh.normals[i]);
        glm::vec3 view = glm::normalize(u.eyePos - glm::vec3(worldPos));
        glm::vec2 uv = hasUv ? mesh.uvs[i] : glm::vec2(0.0f);

        VertexPosition& p = out.positions[i];
        p.clip = glPosition;
        p.clipMask = clipMask(glPosition);
        p.window = p.clipMask ? glm::vec4(0.0f) : viewportTransform(glPosition, u.width, u.height);

        float* v = out.varyingsOf(i);
        for (int k = 0; k < 3; ++k) {
            v[varying::worldPos + k] = worldPos[k];
            v[varying::normal + k] = normal[k];
            v[varying::view + k] = view[k];
        }
        v[varying::uv] = uv.x;
        v[varying::uv + 1] = uv.y;
        if (u.shading == Shading::Vertex)
            writeVertexLighting(u, normal, view, glm::vec3(worldPos), u.colours ? &mesh.colours[i] : nullptr, v);
    }
}

} // namespace phong::soft
