// Messages for the mistakes a new user makes, instead of the option library's own: consumes
// the command line as typed and the subcommand's options; produces one line that names the
// option and says what to type ("did you mean --size?", "--eye takes one value X,Y,Z, like
// --eye 1,2,3", "--shading given twice"), and the mesh-path hints (builtin:teapot, a folder).
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phong::cli {

// Levenshtein distance (insertions, deletions, substitutions), for the suggestions.
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate nearest to `word` when it is near enough to be a typo (a third of its
// length, at least 2 edits), else nothing.
std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& candidates);

// Why `args` (what follows the subcommand's name) do not parse for `command`, in one line,
// or nothing when the walk finds no mistake it knows (the caller then uses CLI11's message).
std::optional<std::string> explainUsage(const CLI::App& command, const std::vector<std::string>& args);

// Before a MESH path is opened: a folder, or a missing file whose name is a built-in's
// ("teapot" → builtin:teapot), is an inputError (exit 3) that says so.
void checkMeshPath(const std::string& mesh);

} // namespace phong::cli
