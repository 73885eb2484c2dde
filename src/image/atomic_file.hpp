// Atomic file output for the writers that encode into memory first (GIF, EXR): the target is
// either the old file, untouched, or the complete new one — the promise writePng makes.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace phong {

// Writes `bytes` to a temporary file beside `path`, syncs it and renames it over `path`.
// Throws backendError (exit 4) "cannot write WHAT 'PATH': reason", leaving no temporary.
void writeFileAtomically(const std::string& path, std::span<const std::uint8_t> bytes, const std::string& what);

// `<path>.tmp.<pid>.<random><suffix>` in the target's folder, so that rename() cannot cross
// file systems; `suffix` lets a tool that picks its format from the name (ffmpeg) still do so.
std::string temporaryPathBeside(const std::string& path, const std::string& suffix = "");

} // namespace phong
