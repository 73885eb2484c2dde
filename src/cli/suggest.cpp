// The walk over the typed arguments that finds the first mistake and says how to mend it, and
// the checks of a MESH path before a loader sees it (see suggest.hpp).
#include "cli/suggest.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <regex>

namespace phong::cli {

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& candidates) {
    std::optional<std::string> best;
    std::size_t bestDistance = std::max<std::size_t>(2, word.size() / 3) + 1, bestPrefix = 0;
    for (const std::string& c : candidates) {
        std::size_t d = editDistance(word, c), prefix = 0;
        while (prefix < std::min(word.size(), c.size()) && word[prefix] == c[prefix]) ++prefix;
        // A tie goes to the longer common start: --wat is --what, not --at.
        if (d < bestDistance || (d == bestDistance && best && prefix > bestPrefix))
            bestDistance = d, bestPrefix = prefix, best = c;
    }
    return best;
}

namespace {

bool isOptionToken(const std::string& s) {
    if (s.size() < 2 || s[0] != '-') return false;
    return !(std::isdigit(static_cast<unsigned char>(s[1])) || s[1] == '.'); // -1, -0.5: a value
}

// The value's shape as the option's help writes it: X,Y,Z, R,G,B[,A], WxH, X,Y.
std::string shapeOf(const CLI::Option& option) {
    static const std::regex shape(R"(\b(WxH|[A-Z](,[A-Z])+(\[,[A-Z]\])?)(?=[\s;:]|$))");
    std::smatch m;
    const std::string& help = option.get_description();
    return std::regex_search(help, m, shape) ? m.str(1) : "";
}

struct Walk {
    const CLI::App& command;
    std::map<const CLI::Option*, std::vector<std::string>> values; // single-value options seen

    const CLI::Option* find(const std::string& token) const {
        std::string name = token.substr(0, token.find('='));
        for (const CLI::Option* o : command.get_options()) {
            const auto& longs = o->get_lnames();
            const auto& shorts = o->get_snames();
            if ((name.starts_with("--") && std::count(longs.begin(), longs.end(), name.substr(2))) ||
                (!name.starts_with("--") && std::count(shorts.begin(), shorts.end(), name.substr(1))))
                return o;
        }
        return nullptr;
    }

    std::vector<std::string> longNames() const {
        std::vector<std::string> names;
        for (const CLI::Option* o : command.get_options())
            for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
        return names;
    }

    std::string unknown(const std::string& token) const {
        std::string name = token.substr(0, token.find('='));
        std::optional<std::string> near = closest(name, longNames());
        return "unknown option " + name + (near ? " (did you mean " + *near + "?)" : "") + "; see phong " +
               command.get_name() + " --help";
    }
};

} // namespace

std::optional<std::string> explainUsage(const CLI::App& command, const std::vector<std::string>& args) {
    Walk walk{command, {}};
    std::size_t positionals = command.get_options([](const CLI::Option* o) { return o->get_positional(); }).size();
    const CLI::Option* lastValued = nullptr; // the option whose value the previous token was
    std::string positional;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& token = args[i];
        if (token == "--") break;
        if (!isOptionToken(token)) {
            std::string shape = lastValued ? shapeOf(*lastValued) : "";
            if (lastValued && shape.find(',') != std::string::npos && args[i - 1].find(',') == std::string::npos) {
                std::string example = args[i - 1];
                for (std::size_t j = i; j < args.size() && !isOptionToken(args[j]); ++j) example += "," + args[j];
                std::string name = lastValued->get_name();
                return name + " takes one value, " + shape + " with commas and no spaces: " + name + " " + example;
            }
            lastValued = nullptr;
            if (positionals > 0 && positional.empty()) {
                positional = token;
                continue;
            }
            return "unexpected argument '" + token + "'" +
                   (positional.empty() ? "" : " (MESH is already '" + positional + "'; give one)") + "; see phong " +
                   command.get_name() + " --help";
        }
        const CLI::Option* option = walk.find(token);
        if (!option) return walk.unknown(token);
        lastValued = nullptr;
        if (option->get_type_size_max() <= 0) continue; // a flag
        bool inline_ = token.find('=') != std::string::npos;
        if (!inline_ && i + 1 >= args.size())
            return option->get_name() + ": needs a value" +
                   (shapeOf(*option).empty() ? "" : " (" + shapeOf(*option) + ")");
        std::string value = inline_ ? token.substr(token.find('=') + 1) : args[++i];
        lastValued = option;
        if (option->get_items_expected_max() != 1) continue; // repeatable, like --light
        std::vector<std::string>& seen = walk.values[option];
        seen.push_back(value);
        if (seen.size() == 2)
            return option->get_name() + ": given twice ('" + seen[0] + "', then '" + seen[1] + "'); give it once";
    }
    return std::nullopt;
}

void checkMeshPath(const std::string& mesh) {
    if (mesh.starts_with("builtin:")) return;
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(mesh, ec)) {
        std::string found;
        for (const fs::directory_entry& e : fs::directory_iterator(mesh, ec)) {
            std::string ext = e.path().extension().string();
            std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
            if ((ext == ".obj" || ext == ".gltf" || ext == ".glb") && found.size() < 200)
                found += (found.empty() ? "" : ", ") + e.path().filename().string();
        }
        throw inputError(mesh, 0,
                         "is a folder; give a mesh file (.obj, .gltf, .glb)" +
                             (found.empty() ? std::string(" (it holds none)") : " in it: " + found));
    }
    if (fs::exists(mesh, ec)) return;
    std::string base = mesh.substr(0, mesh.find(':'));
    for (const char* name : {"teapot", "sphere", "cube", "plane"})
        if (base == name) throw inputError(mesh, 0, std::string("no such file; did you mean builtin:") + mesh + "?");
    throw inputError(mesh, 0, "no such file (MESH: a .obj, .gltf or .glb file, or builtin:teapot|sphere|cube|plane)");
}

} // namespace phong::cli
