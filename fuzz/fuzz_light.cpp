// libFuzzer target: the `--light` grammar (parseLightSpec). A spec that parses must write back
// (formatLightSpec) as a spec that parses again to the same light type.
#include "fuzz_support.hpp"

#include "cli/light_spec.hpp"

#include <phong/error.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text = phong::fuzz::asText(data, size);
    phong::Light light;
    try {
        light = phong::cli::parseLightSpec(text, 1);
    } catch (const phong::Error&) {
        return 0;
    }
    std::string written = phong::cli::formatLightSpec(light);
    try {
        phong::Light again = phong::cli::parseLightSpec(written, 1);
        if (again.type != light.type) __builtin_trap();
    } catch (const phong::Error& e) {
        std::fprintf(stderr, "'%.*s' parsed, but its formatLightSpec '%s' does not: %s\n", int(text.size()),
                     text.data(), written.c_str(), e.what());
        __builtin_trap();
    }
    return 0;
}
