// Fragment stage: pass 2 of a tile — walk its 2×2 quads, build each visible triangle's
// interpolants once, and run phong.frag four pixels at a time.
#include "soft/fragment_stage.hpp"

#include "soft/phong_quad.hpp"
#include "soft/sampler.hpp"
#include "soft/setup.hpp"

#include "shading/phong.hpp"

namespace phong::soft {

using namespace simd;

namespace {

ObjectShading objectShading(const Object& object, const VertexBuffer& vertices, const Mesh& mesh) {
    ObjectShading o;
    o.mesh = &mesh;
    o.vertices = &vertices;
    o.world = object.world;
    o.material = object.material;
    std::shared_ptr<const Texture> map = object.material.diffuseMap ? object.material.diffuseMap : whiteTexture();
    o.colourMap = map.get();
    const Image& base = map->levels.at(0);
    if (base.width == 1 && base.height == 1) { // every filter of a 1×1 map returns its texel
        o.colourMap = nullptr;
        for (int i = 0; i < 3; ++i) o.constantTexel[i] = float(base.pixels[std::size_t(i)]) / 255.0f;
    }
    return o;
}

// Position and varyings of a triangle's vertex, wherever it lives.
struct VertexRef {
    const VertexPosition* position;
    const float* varyings;
};

VertexRef vertexRef(const ObjectShading& o, const TriangleChunk& chunk, std::uint32_t ref) {
    const VertexBuffer& vb = (ref & kClipped) ? chunk.clipped : *o.vertices;
    std::uint32_t i = ref & ~kClipped;
    return {&vb.positions[i], vb.varyingsOf(i)};
}

// phong::shading::flatNormal of the mesh triangle's world-space corners, computed as the gl
// back end computes them: vec3(worldMat · vec4(p, 1)) with glm.
glm::vec3 flatNormalOf(const ObjectShading& o, std::uint32_t primitive) {
    glm::vec3 w[3];
    for (int i = 0; i < 3; ++i)
        w[i] = glm::vec3(o.world * glm::vec4(o.mesh->positions[o.mesh->indices[3 * primitive + std::size_t(i)]], 1.0f));
    return shading::flatNormal(w[0], w[1], w[2]);
}

// A varying at the quad's 4 pixel centres, perspective-correct: (a/w)(x, y) · w.
F4 varyingAt(const Plane& p, F4 xs, F4 ys, F4 w) {
    return (splat(p.a0) + splat(p.dadx) * xs + splat(p.dady) * ys) * w;
}

V3 vec3At(const FragmentStage::Interpolants& in, int at, F4 xs, F4 ys, F4 w) {
    return {varyingAt(in.attribute[at], xs, ys, w), varyingAt(in.attribute[at + 1], xs, ys, w),
            varyingAt(in.attribute[at + 2], xs, ys, w)};
}

// texture(colorMap, v_texCoord).rgb for the quad.
V3 texel(const ObjectShading& o, F4 s, F4 t) {
    if (!o.colourMap) return splat(o.constantTexel);
    QuadCoords coords;
    _mm_storeu_ps(coords.s, s);
    _mm_storeu_ps(coords.t, t);
    QuadColours c = sampleQuad(*o.colourMap, coords);
    return {_mm_loadu_ps(c.r), _mm_loadu_ps(c.g), _mm_loadu_ps(c.b)};
}

} // namespace

FrameShading frameShading(const Scene& scene, const RenderOptions& options, std::span<const VertexBuffer> vertices,
                          std::span<const Mesh* const> meshes) {
    FrameShading f;
    f.shading = options.shading;
    f.twoSided = options.twoSided;
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        f.objects.push_back(objectShading(scene.objects[i], vertices[i], *meshes[i]));
    for (const Light& light : scene.lights)
        f.lights.push_back({light, glm::normalize(light.direction), glm::normalize(light.spotDirection)});
    return f;
}

// phong.frag's main() for the 4 pixels of the quad at (x, y).
QuadColour shadeQuad(const FrameShading& frame, const FragmentStage::Interpolants& in, int x, int y) {
    const ObjectShading& o = frame.objects[in.object];
    const F4 xs = _mm_setr_ps(float(x), float(x + 1), float(x), float(x + 1));
    const F4 ys = _mm_setr_ps(float(y), float(y), float(y + 1), float(y + 1));
    const F4 w = splat(1.0f) / (splat(in.oneOverW.a0) + splat(in.oneOverW.dadx) * xs + splat(in.oneOverW.dady) * ys);
    const Material& mat = o.material;

    V3 md = texel(o, varyingAt(in.attribute[varying::uv], xs, ys, w), varyingAt(in.attribute[varying::uv + 1], xs, ys, w)) *
            splat(mat.diffuse);
    V3 colour = md;
    const bool back = frame.twoSided && !in.front;
    if (frame.shading == Shading::Vertex) {
        V3 d = vec3At(in, back ? varying::dBack : varying::d, xs, ys, w);
        V3 s = vec3At(in, back ? varying::sBack : varying::s, xs, ys, w);
        colour = d * md + s; // vertexLitColour
    } else if (frame.shading != Shading::None) {
        V3 n = frame.shading == Shading::Flat ? splat(in.flatNormal) : normalize(vec3At(in, varying::normal, xs, ys, w));
        if (back) n = -n;
        V3 v = normalize(vec3At(in, varying::view, xs, ys, w));
        quad::SurfaceColours m{md, mat.specular, mat.ambient, mat.emissive, mat.shininess};
        colour = quad::phongTerms(n, v, vec3At(in, varying::worldPos, xs, ys, w), m, frame.lights).colour();
    }
    return {colour.x, colour.y, colour.z};
}

const FragmentStage::Interpolants& FragmentStage::interpolants(const FrameShading& frame, const TileTriangle& t,
                                                               std::uint32_t index) {
    Interpolants& in = cache_[index];
    if (ready_[index]) return in;
    ready_[index] = 1;
    const SetupTriangle& tri = *t.triangle;
    const ObjectShading& o = frame.objects[tri.object];
    VertexRef v[3];
    for (int i = 0; i < 3; ++i) v[i] = vertexRef(o, *t.chunk, tri.vertex[i]);
    const glm::vec4 &w0 = v[0].position->window, &w1 = v[1].position->window, &w2 = v[2].position->window;
    PlaneSetup s = planeSetup(w0, w1, w2);
    in.oneOverW = makePlane(s, w0.w, w1.w, w2.w);
    for (int k = 0; k < o.vertices->stride; ++k)
        in.attribute[k] = makePlane(s, v[0].varyings[k] * w0.w, v[1].varyings[k] * w1.w, v[2].varyings[k] * w2.w);
    in.front = tri.front != 0;
    in.object = tri.object;
    if (frame.shading == Shading::Flat) in.flatNormal = flatNormalOf(o, tri.primitive);
    return in;
}

void FragmentStage::shadeTile(const FrameShading& frame, std::span<const TileTriangle> triangles,
                              const TileBuffers& buffers, int tileX, int tileY, const Framebuffer& fb) {
    cache_.resize(std::max(cache_.size(), triangles.size()));
    ready_.assign(triangles.size(), 0);
    const Image& img = *fb.image;
    int w = std::min(kTileSize, img.width - tileX), h = std::min(kTileSize, img.height - tileY);
    for (int ly = 0; ly < h; ly += 2) {
        for (int lx = 0; lx < w; lx += 2) {
            const std::uint32_t* row0 = &buffers.id[ly * kTileSize + lx];
            const std::uint32_t* row1 = row0 + kTileSize;
            const std::uint32_t ids[4] = {row0[0], row0[1], row1[0], row1[1]};
            unsigned todo = (ids[0] ? 1u : 0u) | (ids[1] ? 2u : 0u) | (ids[2] ? 4u : 0u) | (ids[3] ? 8u : 0u);
            while (todo) {
                std::uint32_t id = ids[__builtin_ctz(todo)];
                unsigned lanes = 0;
                for (unsigned i = 0; i < 4; ++i) lanes |= (ids[i] == id ? 1u : 0u) << i;
                const Interpolants& in = interpolants(frame, triangles[id - 1], id - 1);
                storeQuad(fb, tileX + lx, tileY + ly, lanes, shadeQuad(frame, in, tileX + lx, tileY + ly));
                todo &= ~lanes;
            }
        }
    }
}

} // namespace phong::soft
