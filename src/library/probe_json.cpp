// The pixel probe → JSON (library/probe_json.hpp): the field names `phong probe --json` prints.
#include "library/probe_json.hpp"

namespace phong {

namespace {

using nlohmann::json;

json vec(glm::vec3 v) { return json::array({v.x, v.y, v.z}); }

bool lit(const soft::PixelProbe& p) { return p.shading == Shading::Fragment || p.shading == Shading::Flat; }

json terms(const shading::Terms& t) {
    return {{"diffuse", vec(t.diffuse)},
            {"specular", vec(t.specular)},
            {"ambient", vec(t.ambient)},
            {"emissive", vec(t.emissive)}};
}

} // namespace

const char* shadingName(Shading s) {
    switch (s) {
    case Shading::Fragment:
        return "fragment";
    case Shading::Vertex:
        return "vertex";
    case Shading::None:
        return "none";
    default:
        return "flat";
    }
}

json probeToJson(const soft::PixelProbe& p) {
    json j = {{"x", p.x},
              {"y", p.y},
              {"covered", p.covered},
              {"shading", shadingName(p.shading)},
              {"specular_model", p.blinn ? "blinn" : "phong"},
              {"rgba8", json::array({p.rgba8[0], p.rgba8[1], p.rgba8[2], p.rgba8[3]})}};
    if (!p.covered) return j;
    j.update({{"object", p.object},
              {"triangle", p.triangle},
              {"front", p.front},
              {"vertices", json::array({p.vertices[0], p.vertices[1], p.vertices[2]})},
              {"barycentric", vec(p.barycentric)},
              {"depth", p.depth},
              {"w", p.w},
              {"world_pos", vec(p.worldPos)},
              {"uv", json::array({p.uv.x, p.uv.y})},
              {"colour", vec(p.colour)},
              {"material",
               {{"md", vec(p.material.md)},
                {"ms", vec(p.material.ms)},
                {"ma", vec(p.material.ma)},
                {"me", vec(p.material.me)},
                {"sh", p.material.sh}}}});
    if (p.shading == Shading::Vertex) j.update({{"vertex_d", vec(p.vertexD)}, {"vertex_s", vec(p.vertexS)}});
    if (!lit(p)) return j;
    j.update({{"v_normal", vec(p.vNormal)},
              {"v_normal_length", glm::length(p.vNormal)},
              {"n", vec(p.n)},
              {"v_view", vec(p.vView)},
              {"v_view_length", glm::length(p.vView)},
              {"v", vec(p.v)},
              {"terms", terms(p.terms)}});
    json lights = json::array();
    for (const soft::LightProbe& l : p.lights) {
        json t = terms(l.terms);
        t.erase("emissive");
        lights.push_back({{"l", vec(l.l)},
                          {"r", vec(l.r)},
                          {"h", vec(l.h)},
                          {"n_dot_l", l.nDotL},
                          {"r_dot_v", l.rDotV},
                          {"n_dot_h", l.nDotH},
                          {"attenuation", l.attenuation},
                          {"terms", t}});
    }
    j["lights"] = lights;
    return j;
}

} // namespace phong
