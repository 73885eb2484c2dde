// Parsing of the command line's small values: `X,Y,Z`, `R,G,B[,A]`, `WxH`, numbers.
// Every failure is a usageError naming the flag and what it accepts (exit 2).
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace phong::cli {

// A finite float; `flag` names the option in the message.
float parseNumber(std::string_view flag, std::string_view text);
// Exactly `count` comma-separated finite numbers.
std::vector<float> parseNumbers(std::string_view flag, std::string_view text, std::size_t count);
glm::vec3 parseVector(std::string_view flag, std::string_view text); // X,Y,Z
glm::vec3 parseColour(std::string_view flag, std::string_view text); // R,G,B, each ≥ 0
glm::vec4 parseRgba(std::string_view flag, std::string_view text);   // R,G,B[,A] in [0,1]
glm::ivec2 parseSize(std::string_view flag, std::string_view text);  // WxH, 1..kMaxImageSide, ≤ kMaxFramebufferBytes

inline constexpr int kMaxImageSide = 16384;

// `text` must be one of `accepted` (returned as its index); the message lists them.
std::size_t parseChoice(std::string_view flag, std::string_view text, const std::vector<std::string>& accepted);

} // namespace phong::cli
