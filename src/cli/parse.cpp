#include "cli/parse.hpp"

#include <phong/error.hpp>
#include <phong/limits.hpp>

#include <charconv>
#include <cmath>

namespace phong::cli {

namespace {

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "" : "|") + item;
    return out;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= text.size(); ++i) {
        if (i == text.size() || text[i] == separator) {
            parts.push_back(text.substr(start, i - start));
            start = i + 1;
        }
    }
    return parts;
}

} // namespace

float parseNumber(std::string_view flag, std::string_view text) {
    float value = 0.0f;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value))
        throw usageError(std::string(flag) + ": expected a number, got " + quoted(text));
    return value;
}

std::vector<float> parseNumbers(std::string_view flag, std::string_view text, std::size_t count) {
    std::vector<std::string_view> parts = split(text, ',');
    if (parts.size() != count)
        throw usageError(std::string(flag) + ": expected " + std::to_string(count) + " comma-separated numbers, got " +
                         quoted(text));
    std::vector<float> values;
    for (std::string_view part : parts) values.push_back(parseNumber(flag, part));
    return values;
}

glm::vec3 parseVector(std::string_view flag, std::string_view text) {
    std::vector<float> v = parseNumbers(flag, text, 3);
    return {v[0], v[1], v[2]};
}

glm::vec3 parseColour(std::string_view flag, std::string_view text) {
    glm::vec3 c = parseVector(flag, text);
    if (c.r < 0.0f || c.g < 0.0f || c.b < 0.0f)
        throw usageError(std::string(flag) + ": colour components must be >= 0, got " + quoted(text));
    return c;
}

glm::vec4 parseRgba(std::string_view flag, std::string_view text) {
    std::size_t count = split(text, ',').size() == 4 ? 4 : 3;
    std::vector<float> v = parseNumbers(flag, text, count);
    glm::vec4 c(v[0], v[1], v[2], count == 4 ? v[3] : 1.0f);
    for (int i = 0; i < 4; ++i)
        if (c[i] < 0.0f || c[i] > 1.0f)
            throw usageError(std::string(flag) + ": expected R,G,B[,A] in [0,1], got " + quoted(text));
    return c;
}

glm::ivec2 parseSize(std::string_view flag, std::string_view text) {
    std::size_t x = text.find('x');
    auto side = [&](std::string_view part) {
        int value = 0;
        auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
        if (part.empty() || ec != std::errc() || ptr != part.data() + part.size() || value < 1 ||
            value > kMaxImageSide)
            throw usageError(std::string(flag) + ": expected WxH with sides 1.." + std::to_string(kMaxImageSide) +
                             ", got " + quoted(text));
        return value;
    };
    if (x == std::string_view::npos)
        throw usageError(std::string(flag) + ": expected WxH (e.g. 800x600), got " + quoted(text));
    glm::ivec2 size{side(text.substr(0, x)), side(text.substr(x + 1))};
    checkFramebufferSize(std::string(flag), size.x, size.y);
    return size;
}

std::size_t parseChoice(std::string_view flag, std::string_view text, const std::vector<std::string>& accepted) {
    for (std::size_t i = 0; i < accepted.size(); ++i)
        if (accepted[i] == text) return i;
    throw usageError(std::string(flag) + ": expected " + joined(accepted) + ", got " + quoted(text));
}

} // namespace phong::cli
