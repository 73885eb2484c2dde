// The `--light` grammar of light_spec.hpp: text → phong::Light with one-line usage errors that
// name the light and the field, and phong::Light → text.
#include "cli/light_spec.hpp"

#include "cli/parse.hpp"

#include <phong/error.hpp>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

namespace phong::cli {

namespace {

constexpr std::array<const char*, 3> kTypeNames = {"directional", "point", "spot"};

// The keys each type accepts, in the order formatLightSpec writes them.
std::vector<std::string_view> keysOf(LightType type) {
    switch (type) {
    case LightType::Directional:
        return {"dir", "color", "diffuse", "specular", "ambient", "shadow"};
    case LightType::Point:
        return {"pos", "color", "diffuse", "specular", "ambient", "atten"};
    case LightType::Spot:
        return {"pos", "dir", "color", "diffuse", "specular", "ambient", "atten", "cone", "shadow"};
    }
    return {};
}

std::string joined(const std::vector<std::string_view>& items, std::string_view separator) {
    std::string out;
    for (std::string_view item : items) out += (out.empty() ? "" : std::string(separator)) + std::string(item);
    return out;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= text.size(); ++i)
        if (i == text.size() || text[i] == separator) {
            parts.push_back(text.substr(start, i - start));
            start = i + 1;
        }
    return parts;
}

// One spec being parsed: every failure is `--light #INDEX 'TEXT': WHAT`.
struct Spec {
    std::string_view text;
    int index;

    [[noreturn]] void fail(const std::string& what) const {
        throw usageError("--light #" + std::to_string(index) + " '" + std::string(text) + "': " + what);
    }

    // parse.hpp's parsers, with their message replaced by `KEY: expected WHAT`.
    template <class Parse> auto value(std::string_view key, std::string_view expected, Parse&& parse) const {
        try {
            return parse();
        } catch (const Error&) {
            fail(std::string(key) + ": expected " + std::string(expected));
        }
    }

    glm::vec3 vector(std::string_view key, std::string_view in) const {
        return value(key, "X,Y,Z", [&] { return parseVector(key, in); });
    }
    glm::vec3 direction(std::string_view key, std::string_view in) const {
        glm::vec3 d = vector(key, in);
        if (glm::length(d) == 0.0f) fail(std::string(key) + ": must not be the zero vector");
        return d;
    }
    glm::vec3 colour(std::string_view key, std::string_view in) const {
        return value(key, "R,G,B (each >= 0)", [&] { return parseColour(key, in); });
    }
    glm::vec3 attenuation(std::string_view in) const {
        constexpr std::string_view expected = "kc,kl,kq (each >= 0, not all 0)";
        glm::vec3 k = value("atten", expected, [&] { return parseVector("atten", in); });
        if (k.x < 0.0f || k.y < 0.0f || k.z < 0.0f || k == glm::vec3(0.0f))
            fail("atten: expected " + std::string(expected));
        return k;
    }
    glm::vec2 cone(std::string_view in) const {
        constexpr std::string_view expected = "inner,outer in degrees, 0 < inner < outer < 90";
        std::vector<float> a = value("cone", expected, [&] { return parseNumbers("cone", in, 2); });
        if (!(a[0] > 0.0f && a[0] < a[1] && a[1] < 90.0f)) fail("cone: expected " + std::string(expected));
        return {a[0], a[1]};
    }
};

LightType typeOf(const Spec& spec, std::string_view name) {
    for (std::size_t i = 0; i < kTypeNames.size(); ++i)
        if (name == kTypeNames[i]) return LightType(i);
    spec.fail("expected directional|point|spot, got '" + std::string(name) + "'");
}

void setCone(Light& light, glm::vec2 degrees) {
    light.cosInner = std::cos(glm::radians(degrees.x));
    light.cosOuter = std::cos(glm::radians(degrees.y));
}

std::string number(float x) {
    char buffer[32];
    // general: %g's choice of fixed or exponent (0.0005, not 5e-04), still the shortest digits.
    return {buffer, std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::general).ptr};
}

std::string triple(glm::vec3 v) { return number(v.x) + "," + number(v.y) + "," + number(v.z); }

std::string degreesOf(float cosine) {
    char buffer[32];
    float degrees = float(std::acos(double(cosine)) * 180.0 / glm::pi<double>());
    return {buffer, std::to_chars(buffer, buffer + sizeof buffer, degrees, std::chars_format::general, 6).ptr};
}

} // namespace

Light parseLightSpec(std::string_view text, int index) {
    Spec spec{text, index};
    std::vector<std::string_view> fields = split(text, ':');
    Light light;
    light.type = typeOf(spec, fields[0]);
    if (light.type == LightType::Spot) setCone(light, {20.0f, 30.0f});
    // The spec's shape first (keys known, once each, the required ones there), then values.
    std::vector<std::string_view> accepted = keysOf(light.type);
    std::map<std::string_view, std::string_view> given;
    for (std::size_t i = 1; i < fields.size(); ++i) {
        std::size_t eq = fields[i].find('=');
        if (eq == std::string_view::npos) spec.fail("expected key=value, got '" + std::string(fields[i]) + "'");
        std::string_view key = fields[i].substr(0, eq);
        if (std::find(accepted.begin(), accepted.end(), key) == accepted.end())
            spec.fail(std::string(key) + ": not a key of a " + kTypeNames[std::size_t(light.type)] +
                      " light (accepted: " + joined(accepted, ", ") + ")");
        if (!given.emplace(key, fields[i].substr(eq + 1)).second) spec.fail(std::string(key) + ": given twice");
    }
    if (light.type != LightType::Directional && !given.contains("pos")) spec.fail("missing pos");
    if (light.type == LightType::Spot && !given.contains("dir")) spec.fail("missing dir");
    std::optional<glm::vec3> colour;
    for (std::string_view key : accepted) { // in the table's order, so a message is predictable
        auto it = given.find(key);
        if (it == given.end()) continue;
        std::string_view value = it->second;
        if (key == "dir")
            (light.type == LightType::Spot ? light.spotDirection : light.direction) = spec.direction(key, value);
        else if (key == "pos")
            light.position = spec.vector(key, value);
        else if (key == "color")
            colour = spec.colour(key, value);
        else if (key == "diffuse")
            light.diffuse = spec.colour(key, value);
        else if (key == "specular")
            light.specular = spec.colour(key, value);
        else if (key == "ambient")
            light.ambient = spec.colour(key, value);
        else if (key == "atten")
            light.attenuation = spec.attenuation(value);
        else if (key == "cone")
            setCone(light, spec.cone(value));
        else if (key == "shadow") {
            if (value != "on" && value != "off") spec.fail("shadow: expected on or off");
            light.castsShadow = value == "on";
        }
    }
    // color sets sd and ss; diffuse= and specular= win over it wherever they stand.
    if (colour && !given.contains("diffuse")) light.diffuse = *colour;
    if (colour && !given.contains("specular")) light.specular = *colour;
    return light;
}

std::string formatLightSpec(const Light& light) {
    std::string out = kTypeNames[std::size_t(light.type)];
    for (std::string_view key : keysOf(light.type)) {
        std::string value;
        if (key == "dir")
            value = triple(light.type == LightType::Spot ? light.spotDirection : light.direction);
        else if (key == "pos")
            value = triple(light.position);
        else if (key == "diffuse")
            value = triple(light.diffuse);
        else if (key == "specular")
            value = triple(light.specular);
        else if (key == "ambient")
            value = triple(light.ambient);
        else if (key == "atten")
            value = triple(light.attenuation);
        else if (key == "cone")
            value = degreesOf(light.cosInner) + "," + degreesOf(light.cosOuter);
        else if (key == "shadow" && light.castsShadow)
            value = "on";
        else
            continue; // color: diffuse and specular say it; shadow only when on
        out += ":" + std::string(key) + "=" + value;
    }
    return out;
}

std::string lightSpecHelp() {
    return "Lights: --light TYPE[:key=value]...  (repeatable, at most 8; replaces the sun)\n"
           "  TYPE      directional | point | spot\n"
           "  dir=X,Y,Z        directional: direction to the light [1,1,1]; spot: where it shines (required)\n"
           "  pos=X,Y,Z        point, spot: position (required)\n"
           "  color=R,G,B      sd and ss together\n"
           "  diffuse=R,G,B    sd [0.9,0.9,0.9] (wins over color)\n"
           "  specular=R,G,B   ss [1,1,1] (wins over color)\n"
           "  ambient=R,G,B    sa [0.2,0.2,0.2], summed over the lights\n"
           "  atten=kc,kl,kq   point, spot: 1/(kc + kl*d + kq*d^2) [1,0,0]\n"
           "  cone=inner,outer spot: half-angles in degrees, 0 < inner < outer < 90 [20,30]\n"
           "  shadow=on|off    directional, spot: cast a shadow map [off; --shadows: on]; point lights\n"
           "                   do not cast shadows yet\n"
           "  With --light-dir/-diffuse/-specular/-ambient too, that sun is the first light.\n"
           "  e.g. --light point:pos=0,20,0:color=1,0.9,0.8:atten=1,0,0.001\n"
           "       --light spot:pos=0,30,0:dir=0,-1,0:cone=20,30\n";
}

} // namespace phong::cli
