// Assembles shader variants from the embedded shaders/ files (see shader_variants.hpp).
#include "gl/shader_variants.hpp"

#include "gl/shader_source.hpp"

#include <phong/error.hpp>

#include <cctype>

namespace phong::gl {

namespace {

std::string_view embedded(std::string_view file) {
    std::string_view text = shaderSource(file);
    if (text.empty()) throw backendError("gl: shader " + std::string(file) + " is not embedded in the binary");
    return text;
}

// Replaces each line `#include "NAME"` with the embedded text of NAME, itself expanded.
// The depth bound catches a file that includes itself.
std::string expandIncludes(std::string_view text, std::string_view file, int depth = 0) {
    if (depth > 8) throw backendError("gl: shader " + std::string(file) + ": #include nested too deeply");
    constexpr std::string_view directive = "#include \"";
    std::string out;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        std::size_t next = end == std::string_view::npos ? text.size() : end + 1;
        std::string_view line = text.substr(pos, next - pos);
        if (line.starts_with(directive)) {
            std::size_t close = line.find('"', directive.size());
            std::string_view name = line.substr(directive.size(), close - directive.size());
            out += expandIncludes(embedded(name), name, depth + 1);
            if (!out.ends_with('\n')) out += '\n';
        } else {
            out += line;
        }
        pos = next;
    }
    return out;
}

} // namespace

std::string_view shadingDefine(Shading shading) {
    switch (shading) {
    case Shading::Fragment:
        return "PHONG_SHADING_FRAGMENT";
    case Shading::Vertex:
        return "PHONG_SHADING_VERTEX";
    case Shading::None:
        return "PHONG_SHADING_NONE";
    case Shading::Flat:
        return "PHONG_SHADING_FLAT";
    }
    return "PHONG_SHADING_FRAGMENT";
}

std::string aovDefine(std::string_view aov) {
    std::string define = "PHONG_AOV_";
    for (char c : aov) define += char(std::toupper(static_cast<unsigned char>(c)));
    return define;
}

std::string shaderVariant(std::string_view file, Shading shading, std::string_view aov) {
    std::string text = expandIncludes(embedded(file), file);
    // GLSL ES requires #version to be the first line; the mode's #define goes right after.
    if (!text.starts_with("#version"))
        throw backendError("gl: shader " + std::string(file) + " does not start with #version");
    std::size_t eol = text.find('\n');
    std::string defines = "#define " + std::string(shadingDefine(shading)) + " 1\n";
    if (!aov.empty()) defines += "#define PHONG_AOV 1\n#define " + aovDefine(aov) + " 1\n";
    text.insert(eol + 1, defines);
    return text;
}

} // namespace phong::gl
