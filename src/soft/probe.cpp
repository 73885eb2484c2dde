// The pixel probe: the pipeline of soft_renderer.cpp for one pixel, with every value kept.
#include "soft/probe.hpp"

#include "soft/binner.hpp"
#include "soft/fragment_stage.hpp"
#include "soft/primitive_assembly.hpp"
#include "soft/rasterizer.hpp"
#include "soft/sampler.hpp"
#include "soft/setup.hpp"
#include "soft/shadow_map.hpp"
#include "soft/vertex_stage.hpp"

#include "shading/faces.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <memory>
#include <span>
#include <thread>

namespace phong::soft {

namespace {

// The frame up to the rasterizer: every object's shaded vertices and assembled triangles.
struct Geometry {
    std::vector<std::unique_ptr<Mesh>> owned; // meshes given smooth normals, as render() does
    std::vector<const Mesh*> meshes;
    std::vector<VertexBuffer> vertices;
    std::vector<TriangleChunk> chunks; // one per object, in draw order
};

Geometry runGeometry(const Scene& scene, const RenderOptions& options) {
    Geometry g;
    for (const Object& object : scene.objects) {
        if (!object.mesh) throw backendError("soft: an object has no mesh");
        const Mesh* mesh = object.mesh.get();
        if (mesh->normals.size() != mesh->positions.size()) {
            g.owned.push_back(std::make_unique<Mesh>(*mesh));
            computeSmoothNormals(*g.owned.back());
            mesh = g.owned.back().get();
        }
        g.meshes.push_back(mesh);
    }
    g.vertices.resize(scene.objects.size());
    g.chunks.resize(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        VertexBuffer& vb = g.vertices[i];
        const VertexUniforms u = vertexUniforms(scene.objects[i], scene, options);
        vb.stride = varyingStride(u);
        vb.resize(g.meshes[i]->positions.size());
        runVertexStage(*g.meshes[i], u, 0, vb.size(), vb);
        g.chunks[i].clipped.stride = vb.stride;
        AssemblyInput in{g.meshes[i], &vb, std::uint16_t(i), options.width, options.height,
                         tileGrid(options.width, options.height).tilesX,
                         shading::cullFor(scene.objects[i].material, options)};
        assembleTriangles(in, 0, g.meshes[i]->triangleCount(), g.chunks[i]);
    }
    return g;
}

struct Winner {
    const SetupTriangle* triangle = nullptr;
    const TriangleChunk* chunk = nullptr;
};

// Pass 1 for one tile: every triangle touching it, in draw order, through the same rasterizer
// (fill rule and 24-bit depth LESS); the id at a pixel names its winner.
struct TileDepth {
    int tileX = -1, tileY = -1;
    std::unique_ptr<TileBuffers> buffers = std::make_unique<TileBuffers>();
    std::vector<Winner> list;

    void rasterize(const Geometry& g, int x, int glY) {
        tileX = x & ~(kTileSize - 1), tileY = glY & ~(kTileSize - 1);
        clearTile(*buffers);
        list.clear();
        for (const TriangleChunk& chunk : g.chunks)
            for (const SetupTriangle& t : chunk.triangles) {
                if (t.maxX < tileX || t.minX >= tileX + kTileSize || t.maxY < tileY || t.minY >= tileY + kTileSize) continue;
                list.push_back({&t, &chunk});
                rasterizeTriangle(t, std::uint32_t(list.size()), tileX, tileY, *buffers);
            }
    }
    Winner winner(const Geometry& g, int x, int glY) {
        if ((x & ~(kTileSize - 1)) != tileX || (glY & ~(kTileSize - 1)) != tileY) rasterize(g, x, glY);
        std::uint32_t id = buffers->id[(glY - tileY) * kTileSize + (x - tileX)];
        return id ? list[id - 1] : Winner{};
    }
};

// The planes FragmentStage::interpolants builds: 1/w and every varying / w.
struct Planes {
    Plane oneOverW;
    Plane attribute[varying::max];
};

Planes planesOf(const Winner& win, const VertexBuffer& vb) {
    const VertexPosition* pos[3];
    const float* vary[3];
    for (int i = 0; i < 3; ++i) {
        std::uint32_t ref = win.triangle->vertex[i];
        const VertexBuffer& from = (ref & kClipped) ? win.chunk->clipped : vb;
        pos[i] = &from.positions[ref & ~kClipped];
        vary[i] = from.varyingsOf(ref & ~kClipped);
    }
    const glm::vec4 &w0 = pos[0]->window, &w1 = pos[1]->window, &w2 = pos[2]->window;
    PlaneSetup s = planeSetup(w0, w1, w2);
    Planes p;
    p.oneOverW = makePlane(s, w0.w, w1.w, w2.w);
    for (int k = 0; k < vb.stride; ++k) p.attribute[k] = makePlane(s, vary[0][k] * w0.w, vary[1][k] * w1.w, vary[2][k] * w2.w);
    return p;
}

// A varying at pixel centre (x, y), perspective-correct, in the fragment stage's float order.
float varyingAt(const Plane& p, float x, float y, float w) { return p.at(x, y) * w; }
float wAt(const Planes& p, float x, float y) { return 1.0f / p.oneOverW.at(x, y); }

glm::vec3 vec3At(const Planes& p, int at, float x, float y) {
    float w = wAt(p, x, y);
    return {varyingAt(p.attribute[at], x, y, w), varyingAt(p.attribute[at + 1], x, y, w),
            varyingAt(p.attribute[at + 2], x, y, w)};
}

// texture(map, v_texCoord).rgb at the pixel: the sampler takes the pixel's whole 2×2 quad
// (its LOD comes from the quad's uv differences, helper pixels included).
glm::vec3 texelAt(const MapShading& map, const Planes& p, int x, int glY) {
    if (!map.texture) return map.constant;
    const int qx = x & ~1, qy = glY & ~1;
    QuadCoords coords;
    for (int i = 0; i < 4; ++i) {
        float px = float(qx + (i & 1)), py = float(qy + (i >> 1)), w = wAt(p, px, py);
        coords.s[i] = varyingAt(p.attribute[varying::uv], px, py, w);
        coords.t[i] = varyingAt(p.attribute[varying::uv + 1], px, py, w);
    }
    QuadColours c = sampleQuad(*map.texture, coords);
    int lane = (x & 1) + 2 * (glY & 1);
    return {c.r[lane], c.g[lane], c.b[lane]};
}

glm::vec3 worldCorner(const Object& o, const Mesh& m, std::uint32_t index) {
    return glm::vec3(o.world * glm::vec4(m.positions[index], 1.0f));
}

// Barycentrics of p in triangle (a, b, c), all in world space: perspective-correct by
// construction, and relative to the mesh triangle even when the clipper cut it.
glm::vec3 barycentricOf(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    glm::vec3 e0 = b - a, e1 = c - a, d = p - a;
    float d00 = glm::dot(e0, e0), d01 = glm::dot(e0, e1), d11 = glm::dot(e1, e1);
    float d20 = glm::dot(d, e0), d21 = glm::dot(d, e1), det = d00 * d11 - d01 * d01;
    float beta = (d11 * d20 - d01 * d21) / det, gamma = (d00 * d21 - d01 * d20) / det;
    return {1.0f - beta - gamma, beta, gamma};
}

void lightFragment(PixelProbe& out, const Scene& scene, std::span<const ShadowMap> shadows) {
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        LightProbe lp;
        shading::Incidence in = shading::incidence(light, out.worldPos);
        lp.l = in.l;
        lp.attenuation = in.attenuation;
        lp.r = shading::reflectToLight(out.n, in.l);
        lp.h = glm::normalize(in.l + out.v);
        lp.nDotL = glm::dot(out.n, in.l);
        lp.rDotV = glm::dot(lp.r, out.v);
        lp.nDotH = glm::dot(out.n, lp.h);
        lp.terms = shading::lightTerms(out.n, out.v, out.worldPos, out.material, light);
        if (i < shadows.size() && shadows[i].size) { // phong_lighting.glsl's PHONG_SHADOWS
            lp.shadow = shadowFactorAt(shadows[i], out.worldPos);
            lp.terms.diffuse *= lp.shadow;
            lp.terms.specular *= lp.shadow;
        }
        out.terms.diffuse += lp.terms.diffuse; // the order of shading::phongTerms
        out.terms.specular += lp.terms.specular;
        out.terms.ambient += lp.terms.ambient;
        out.lights.push_back(lp);
    }
    out.terms.emissive = out.material.me;
    out.colour = out.terms.colour();
}

// Vertex lighting's colour d ⊗ md + s, split into the four terms for the per-term images:
// ambient and emissive are constant over the triangle, so s − ambient − emissive is the
// interpolated specular (up to rounding).
void splitVertexLighting(PixelProbe& out, const Scene& scene, const Material& mat) {
    shading::Terms t;
    t.diffuse = out.vertexD * out.material.md;
    for (const Light& light : scene.lights) t.ambient += light.ambient * mat.ambient;
    t.emissive = mat.emissive;
    t.specular = out.vertexS - t.ambient - t.emissive;
    out.terms = t;
}

void shadeFragment(PixelProbe& out, const Scene& scene, const ObjectShading& o, const Planes& p, bool back,
                   std::span<const ShadowMap> shadows) {
    const float fx = float(out.x), fy = float(out.glY);
    const Material& mat = o.material;
    out.uv = {varyingAt(p.attribute[varying::uv], fx, fy, out.w), varyingAt(p.attribute[varying::uv + 1], fx, fy, out.w)};
    out.material.md = texelAt(o.colourMap, p, out.x, out.glY) * mat.diffuse;
    if (o.vertexColours) out.material.md *= vec3At(p, varying::colour, fx, fy);
    out.material.ma = mat.ambient;
    out.material.sh = mat.shininess;
    out.worldPos = vec3At(p, varying::worldPos, fx, fy);
    if (out.shading == Shading::None) {
        out.colour = out.terms.diffuse = out.material.md; // texturing only: md is the whole colour
        return;
    }
    out.vNormal = vec3At(p, varying::normal, fx, fy);
    out.vView = vec3At(p, varying::view, fx, fy);
    const Object& object = scene.objects[out.object];
    out.n = out.shading == Shading::Flat ? shading::flatNormal(worldCorner(object, *o.mesh, out.vertices[0]),
                                                               worldCorner(object, *o.mesh, out.vertices[1]),
                                                               worldCorner(object, *o.mesh, out.vertices[2]))
                                         : glm::normalize(out.vNormal);
    if (back) out.n = -out.n;
    out.v = glm::normalize(out.vView);
    const bool vertexLit = out.shading == Shading::Vertex; // which ignores the specular and emissive maps
    out.material.ms = vertexLit ? mat.specular : texelAt(o.specularMap, p, out.x, out.glY).x * mat.specular;
    out.material.me = vertexLit ? mat.emissive : texelAt(o.emissiveMap, p, out.x, out.glY) * mat.emissive;
    // For vertex lighting: the vectors at the fragment, for the per-term images (no shadows:
    // the colour is lit per vertex).
    lightFragment(out, scene, vertexLit ? std::span<const ShadowMap>() : shadows);
    if (!vertexLit) return;
    out.vertexD = vec3At(p, back ? varying::dBack : varying::d, fx, fy);
    out.vertexS = vec3At(p, back ? varying::sBack : varying::s, fx, fy);
    out.colour = shading::vertexLitColour({out.vertexD, out.vertexS}, out.material.md);
    splitVertexLighting(out, scene, mat);
}

} // namespace

struct ProbeFrame::State {
    const Scene& scene;
    RenderOptions options;
    Geometry geometry;
    FrameShading frame;
    TileDepth tile;
    std::vector<ShadowMap> shadows; // issue 17: per light, as the soft renderer draws them
};

ProbeFrame::ProbeFrame(const Scene& scene, const RenderOptions& options) {
    Geometry g = runGeometry(scene, options);
    FrameShading frame = frameShading(scene, options, g.vertices, g.meshes);
    std::vector<ShadowMap> shadows;
    if (options.shading == Shading::Fragment || options.shading == Shading::Flat) {
        const int threads = options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency());
        ThreadPool pool(std::clamp(threads, 1, 64));
        shadows = renderShadowMaps(scene, g.meshes, options, pool);
    }
    state_.reset(new State{scene, options, std::move(g), std::move(frame), {}, std::move(shadows)});
}

ProbeFrame::~ProbeFrame() = default;

PixelProbe ProbeFrame::probe(int x, int y) {
    const Scene& scene = state_->scene;
    const RenderOptions& options = state_->options;
    if (x < 0 || y < 0 || x >= options.width || y >= options.height)
        throw usageError("--pixel: " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                         std::to_string(options.width) + "x" + std::to_string(options.height) + " image");
    PixelProbe out;
    out.x = x, out.y = y, out.glY = options.height - 1 - y; // the PNG's rows are flipped GL rows
    out.shading = options.shading;
    out.blinn = options.specular == SpecularModel::Blinn;
    out.material.blinn = out.blinn;
    const Geometry& g = state_->geometry;
    Winner win = state_->tile.winner(g, x, out.glY);
    if (!win.triangle) {
        for (int i = 0; i < 4; ++i) out.rgba8[i] = shading::toUnorm8(scene.background[i]);
        return out;
    }
    out.covered = true;
    out.object = win.triangle->object;
    out.triangle = win.triangle->primitive;
    out.front = win.triangle->front != 0;
    const Mesh& mesh = *g.meshes[out.object];
    for (int i = 0; i < 3; ++i) out.vertices[i] = mesh.indices[3 * std::size_t(out.triangle) + std::size_t(i)];

    Planes planes = planesOf(win, g.vertices[out.object]);
    out.w = wAt(planes, float(x), float(out.glY));
    out.depth = win.triangle->z.at(float(x), float(out.glY));
    const ObjectShading& o = state_->frame.objects[out.object];
    shadeFragment(out, scene, o, planes, o.twoSided && !out.front, state_->shadows);
    const Object& object = scene.objects[out.object];
    out.barycentric = barycentricOf(out.worldPos, worldCorner(object, mesh, out.vertices[0]),
                                    worldCorner(object, mesh, out.vertices[1]), worldCorner(object, mesh, out.vertices[2]));
    for (int i = 0; i < 3; ++i) out.rgba8[i] = shading::toUnorm8(out.colour[i]);
    out.rgba8[3] = 255;
    return out;
}

PixelProbe probePixel(const Scene& scene, const RenderOptions& options, int x, int y) {
    return ProbeFrame(scene, options).probe(x, y);
}

} // namespace phong::soft
