// Strict JSON values with pointers (see json_value.hpp).

#include "scene/json_value.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace phong::json {
namespace {

// Finds nesting deeper than kMaxDepth without recursing: brackets outside strings.
bool tooDeep(std::string_view text) {
    int depth = 0;
    bool inString = false, escaped = false;
    for (char c : text) {
        if (inString) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxDepth) return true;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return false;
}

int lineOf(std::string_view text, std::size_t byte) {
    byte = std::min(byte, text.size());
    return 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(byte), '\n'));
}

// nlohmann's what() is "[json.exception.parse_error.101] parse error at line 1, column 2: why";
// the location is already in FILE:LINE, so only "why" is kept.
std::string reasonOf(const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    std::size_t column = what.find("column ");
    std::size_t colon = column == std::string::npos ? std::string::npos : what.find(": ", column);
    return colon == std::string::npos ? what : what.substr(colon + 2);
}

std::string formatNumber(double x) {
    std::ostringstream out;
    out << x;
    return out.str();
}

} // namespace

nlohmann::json parse(const std::string& file, std::string_view text, int line) {
    if (tooDeep(text))
        throw inputError(file, line, "invalid JSON: nested deeper than " + std::to_string(kMaxDepth) + " levels");
    try {
        return nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::parse_error& e) {
        throw inputError(file, line > 0 ? line : lineOf(text, e.byte == 0 ? 0 : e.byte - 1), "invalid JSON: " + reasonOf(e));
    } catch (const nlohmann::json::out_of_range&) { // 406: a number too large for a double (1e412)
        throw inputError(file, line, "invalid JSON: a number is out of range");
    }
}

std::string childPointer(const std::string& parent, std::string_view key) {
    std::string out = parent + "/";
    for (char c : key) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

Error Value::error(const std::string& what) const {
    return inputError(*file_, 0, pointer_.empty() ? what : pointer_ + ": " + what);
}

const Value& Value::expectObject() const {
    if (!value_->is_object()) throw error("expected an object");
    return *this;
}

std::optional<Value> Value::find(std::string_view key) const {
    expectObject();
    auto it = value_->find(key);
    if (it == value_->end()) return std::nullopt;
    return Value(*file_, *it, childPointer(pointer_, key));
}

Value Value::get(std::string_view key) const {
    std::optional<Value> v = find(key);
    if (!v) throw error("missing required key '" + std::string(key) + "'");
    return *v;
}

void Value::onlyKeys(std::initializer_list<std::string_view> accepted) const {
    expectObject();
    for (const auto& [key, ignoredValue] : value_->items()) {
        if (std::find(accepted.begin(), accepted.end(), key) != accepted.end()) continue;
        std::string list;
        for (std::string_view a : accepted) list += (list.empty() ? "" : ", ") + std::string(a);
        throw inputError(*file_, 0, childPointer(pointer_, key) + ": unknown key (accepted: " + list + ")");
    }
}

const Value& Value::expectArray() const {
    if (!value_->is_array()) throw error("expected an array");
    return *this;
}

std::size_t Value::size() const { return expectArray().value_->size(); }

Value Value::operator[](std::size_t i) const {
    expectArray();
    return Value(*file_, (*value_)[i], pointer_ + "/" + std::to_string(i));
}

double Value::number() const {
    // nlohmann turns an overflowing literal (1e999) into infinity; no JSON number is infinite.
    if (!value_->is_number() || !std::isfinite(value_->get<double>())) throw error("expected a number");
    return value_->get<double>();
}

double Value::positive() const {
    if (!value_->is_number() || !(value_->get<double>() > 0.0) || !std::isfinite(value_->get<double>()))
        throw error("expected a number > 0");
    return value_->get<double>();
}

double Value::inRange(double lo, double hi) const {
    double x = value_->is_number() ? value_->get<double>() : std::nan("");
    if (!(x >= lo && x <= hi)) throw error("expected a number in [" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
    return x;
}

std::size_t Value::index() const {
    if (!value_->is_number_unsigned() && !(value_->is_number_integer() && value_->get<long long>() >= 0))
        throw error("expected an integer ≥ 0");
    std::uint64_t i = value_->get<std::uint64_t>();
    if (i > std::numeric_limits<std::uint32_t>::max()) throw error("expected an integer ≥ 0 (at most 2^32 − 1)");
    return std::size_t(i);
}

std::size_t Value::indexBelow(std::size_t count, const char* what) const {
    std::size_t i = index();
    if (i >= count)
        throw error("index " + std::to_string(i) + " out of range (" + std::to_string(count) + " " + what + ")");
    return i;
}

std::string Value::string() const {
    if (!value_->is_string()) throw error("expected a string");
    return value_->get<std::string>();
}

bool Value::boolean() const {
    if (!value_->is_boolean()) throw error("expected true or false");
    return value_->get<bool>();
}

std::vector<float> Value::numbers(std::size_t n) const {
    auto bad = [&] { return error("expected " + std::to_string(n) + " numbers"); };
    if (!value_->is_array() || value_->size() != n) throw bad();
    std::vector<float> out;
    for (const nlohmann::json& x : *value_) {
        if (!x.is_number() || !std::isfinite(x.get<double>()) || std::abs(x.get<double>()) > 3.4e38) throw bad();
        out.push_back(x.get<float>());
    }
    return out;
}

glm::vec3 Value::vec3() const {
    if (!value_->is_array() || value_->size() != 3) throw error("expected [X, Y, Z]");
    try {
        std::vector<float> v = numbers(3);
        return {v[0], v[1], v[2]};
    } catch (const Error&) {
        throw error("expected [X, Y, Z]");
    }
}

glm::vec3 Value::colour() const {
    auto bad = [&] { return error("expected [R, G, B], each ≥ 0"); };
    if (!value_->is_array() || value_->size() != 3) throw bad();
    glm::vec3 c;
    try {
        std::vector<float> v = numbers(3);
        c = {v[0], v[1], v[2]};
    } catch (const Error&) {
        throw bad();
    }
    if (c.r < 0.0f || c.g < 0.0f || c.b < 0.0f) throw bad();
    return c;
}

} // namespace phong::json
