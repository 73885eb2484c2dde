// Strict reading of untrusted JSON (glTF, scene files). Consumes a file's text; produces
// values that know their JSON pointer, so that every error reads
// `FILE: /objects/2/material/shininess: expected a number > 0` (exit 3).
#pragma once

#include <phong/error.hpp>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace phong::json {

// Parses `text` (the contents of `file`). Malformed JSON → `FILE:LINE: invalid JSON: why`;
// nesting deeper than kMaxDepth is refused before parsing (nlohmann's parser recurses).
// `line` > 0: `text` is that one line of `file` (JSON Lines), and every error names it.
nlohmann::json parse(const std::string& file, std::string_view text, int line = 0);
inline constexpr int kMaxDepth = 128;

// A value inside a parsed document. Cheap to copy: a reference and a pointer string.
class Value {
  public:
    Value(const std::string& file, const nlohmann::json& value, std::string pointer = {})
        : file_(&file), value_(&value), pointer_(std::move(pointer)) {}

    const nlohmann::json& raw() const { return *value_; }
    const std::string& pointer() const { return pointer_; }
    const std::string& file() const { return *file_; }
    Error error(const std::string& what) const;

    // Objects. `get` requires the key, `find` allows it to be absent. `onlyKeys` makes any
    // other key an error (it names the key and the accepted ones).
    const Value& expectObject() const;
    std::optional<Value> find(std::string_view key) const;
    Value get(std::string_view key) const;
    void onlyKeys(std::initializer_list<std::string_view> accepted) const;

    // Arrays.
    const Value& expectArray() const;
    std::size_t size() const; // of an array
    Value operator[](std::size_t i) const;

    // Scalars, each with the message of what was expected.
    double number() const;                   // "expected a number"
    double positive() const;                 // "expected a number > 0"
    double inRange(double lo, double hi) const; // "expected a number in [lo, hi]"
    std::size_t index() const;               // "expected an integer ≥ 0"
    std::size_t indexBelow(std::size_t count, const char* what) const; // "... (N WHAT)"
    std::string string() const;              // "expected a string"
    bool boolean() const;                    // "expected true or false"
    glm::vec3 vec3() const;                  // "expected [X, Y, Z]"
    glm::vec3 colour() const;                // "expected [R, G, B], each ≥ 0"
    // An array of exactly `n` numbers (vectors, quaternions, matrices): "expected N numbers".
    std::vector<float> numbers(std::size_t n) const;

  private:
    const std::string* file_;
    const nlohmann::json* value_;
    std::string pointer_;
};

// The pointer of `key` below `parent` (RFC 6901: `~` → `~0`, `/` → `~1`).
std::string childPointer(const std::string& parent, std::string_view key);

} // namespace phong::json
