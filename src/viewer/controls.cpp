// The viewer's controls (see controls.hpp): one table, read by the ImGui panel and the web page.
#include "viewer/controls.hpp"

#include "shading/light_block.hpp"

#include <algorithm>
#include <cstdio>

namespace phong::viewer {
namespace {

const std::vector<std::string> kShadings = {"fragment", "vertex", "none", "flat"};
const std::vector<std::string> kBackends = {"gl", "soft"};
const std::vector<std::string> kLightTypes = {"directional", "point", "spot"};

Control vec(std::string id, std::string label, std::string group, ControlKind kind, float* v, float lo, float hi) {
    Control c{std::move(id), std::move(label), std::move(group), kind, v, 0, {}, lo, hi};
    return c;
}

Control choice(std::string id, std::string label, std::string group, int current, const std::vector<std::string>& all) {
    Control c{std::move(id), std::move(label), std::move(group), ControlKind::Choice, nullptr, current, all, 0, 0};
    return c;
}

void addLightControls(std::vector<Control>& out, Light& light, int i) {
    std::string p = "light" + std::to_string(i) + ".";
    std::string g = "Light " + std::to_string(i);
    out.push_back(choice(p + "type", "type", g, int(light.type), kLightTypes));
    if (light.type == LightType::Directional)
        out.push_back(vec(p + "direction", "direction to the light", g, ControlKind::Vector, &light.direction.x, -1, 1));
    else
        out.push_back(vec(p + "position", "position", g, ControlKind::Vector, &light.position.x, -60, 60));
    out.push_back(vec(p + "sd", "sd (diffuse)", g, ControlKind::Colour, &light.diffuse.x, 0, 1));
    out.push_back(vec(p + "ss", "ss (specular)", g, ControlKind::Colour, &light.specular.x, 0, 1));
    out.push_back(vec(p + "sa", "sa (ambient)", g, ControlKind::Colour, &light.ambient.x, 0, 1));
    if (light.type == LightType::Directional) return;
    out.push_back(vec(p + "attenuation", "kc, kl, kq", g, ControlKind::Vector, &light.attenuation.x, 0, 0.05f));
    if (light.type != LightType::Spot) return;
    out.push_back(vec(p + "spotDirection", "spot direction", g, ControlKind::Vector, &light.spotDirection.x, -1, 1));
    out.push_back(vec(p + "cosInner", "cos inner cone", g, ControlKind::Scalar, &light.cosInner, 0, 1));
    out.push_back(vec(p + "cosOuter", "cos outer cone", g, ControlKind::Scalar, &light.cosOuter, 0, 1));
}

void applyChoice(ViewerState& state, const std::string& id, int index) {
    if (id == "shading") state.options.shading = Shading(index);
    if (id == "backend") state.backend = Backend(index);
    if (id == "object") state.object = index;
    if (id.rfind("light", 0) == 0 && id.ends_with(".type")) {
        Light& light = state.scene.lights.at(std::size_t(std::stoi(id.substr(5))));
        light.type = LightType(index);
        // A point or spot light needs a place; put it where the sun shines from.
        if (light.type != LightType::Directional && light.position == glm::vec3(0.0f))
            light.position = glm::normalize(light.direction) * 40.0f;
    }
}

// Keeps the model's preconditions (DESIGN.md §2): sh > 0, colours ≥ 0, directions non-zero.
void clampToModel(const Control& c, float* v, int n) {
    if (c.id == "sh") v[0] = std::max(v[0], 0.01f);
    if (c.kind == ControlKind::Colour)
        for (int i = 0; i < n; ++i) v[i] = std::max(v[i], 0.0f);
    bool direction = c.id.ends_with("direction") || c.id.ends_with("Direction");
    if (direction && n == 3 && v[0] == 0.0f && v[1] == 0.0f && v[2] == 0.0f) v[1] = 1e-3f;
}

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char ch : s) {
        if (ch == '"' || ch == '\\') out += '\\';
        out += ch;
    }
    return out + "\"";
}

std::string number(float x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", double(x));
    return buffer;
}

} // namespace

std::vector<Control> controls(ViewerState& state) {
    std::vector<Control> out;
    const std::vector<std::string> glOnly = {"gl"};
    out.push_back(choice("backend", "back end", "View", int(state.backend), state.softAvailable ? kBackends : glOnly));
    out.push_back(choice("shading", "shading (keys 1-4)", "View", int(state.options.shading), kShadings));
    if (!state.scene.objects.empty()) {
        state.object = std::clamp(state.object, 0, int(state.scene.objects.size()) - 1);
        if (state.scene.objects.size() > 1) {
            std::vector<std::string> names;
            for (std::size_t i = 0; i < state.scene.objects.size(); ++i) names.push_back("object " + std::to_string(i));
            out.push_back(choice("object", "material of", "Material", state.object, names));
        }
        Material& m = state.material();
        out.push_back(vec("md", "md factor (diffuse)", "Material", ControlKind::Colour, &m.diffuse.x, 0, 1));
        out.push_back(vec("ms", "ms (specular)", "Material", ControlKind::Colour, &m.specular.x, 0, 1));
        out.push_back(vec("ma", "ma (ambient)", "Material", ControlKind::Colour, &m.ambient.x, 0, 1));
        out.push_back(vec("me", "me (emissive)", "Material", ControlKind::Colour, &m.emissive.x, 0, 1));
        out.push_back(vec("sh", "sh (shininess)", "Material", ControlKind::Scalar, &m.shininess, 0.5f, 200));
    }
    for (std::size_t i = 0; i < state.scene.lights.size(); ++i) addLightControls(out, state.scene.lights[i], int(i));
    return out;
}

bool setControl(ViewerState& state, const std::string& id, const float* values, int count) {
    std::vector<Control> all = controls(state);
    auto it = std::find_if(all.begin(), all.end(), [&](const Control& c) { return c.id == id; });
    if (it == all.end() || count < 1) return false;
    if (it->kind == ControlKind::Choice) {
        int index = std::clamp(int(values[0]), 0, int(it->choices.size()) - 1);
        applyChoice(state, id, index);
        return true;
    }
    int n = it->kind == ControlKind::Scalar ? 1 : 3;
    if (count < n) return false;
    float v[3] = {values[0], n > 1 ? values[1] : 0.0f, n > 2 ? values[2] : 0.0f};
    clampToModel(*it, v, n);
    std::copy(v, v + n, it->value);
    return true;
}

bool addLight(ViewerState& state) {
    if (int(state.scene.lights.size()) >= shading::kMaxLights) return false;
    Light light;
    light.type = LightType::Point;
    light.position = glm::vec3(-30.0f, 30.0f, 30.0f);
    light.ambient = glm::vec3(0.0f); // the sun already gives the ambient term
    state.scene.lights.push_back(light);
    return true;
}

bool removeLight(ViewerState& state) {
    if (state.scene.lights.size() <= 1) return false;
    state.scene.lights.pop_back();
    return true;
}

std::string controlsJson(ViewerState& state) {
    const char* kinds[] = {"colour", "vector", "scalar", "choice"};
    std::string json = "[";
    for (const Control& c : controls(state)) {
        if (json.size() > 1) json += ",";
        json += "{\"id\":" + quoted(c.id) + ",\"label\":" + quoted(c.label) + ",\"group\":" + quoted(c.group) +
                ",\"kind\":" + quoted(kinds[int(c.kind)]) + ",\"min\":" + number(c.min) + ",\"max\":" + number(c.max);
        if (c.kind == ControlKind::Choice) {
            json += ",\"value\":[" + std::to_string(c.choice) + "],\"choices\":[";
            for (std::size_t i = 0; i < c.choices.size(); ++i) json += (i ? "," : "") + quoted(c.choices[i]);
            json += "]";
        } else {
            int n = c.kind == ControlKind::Scalar ? 1 : 3;
            json += ",\"value\":[";
            for (int i = 0; i < n; ++i) json += (i ? "," : "") + number(c.value[i]);
            json += "]";
        }
        json += "}";
    }
    return json + "]";
}

} // namespace phong::viewer
