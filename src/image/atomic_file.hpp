// Atomic file output for the writers that encode into memory first (GIF, EXR): the target is
// either the old file, untouched, or the complete new one — the promise writePng makes.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace phong {

// When the data reaches the disk. Either way the rename makes the target whole or untouched for
// every process that reads it, a killed writer included; only an OS crash or a power cut can
// tell them apart: Now syncs the temporary before the rename (one file: `phong render`), Later
// leaves it to the caller's syncFolders() after many files (a batch: an fsync per small
// file would cost more than rendering it).
enum class Sync { Now, Later };

// Writes `bytes` to a temporary file beside `path`, syncs it (Sync::Now) and renames it over
// `path`. Throws backendError (exit 4) "cannot write WHAT 'PATH': reason", leaving no temporary.
void writeFileAtomically(const std::string& path, std::span<const std::uint8_t> bytes, const std::string& what,
                         Sync sync = Sync::Now);

// syncfs() of the file system holding each folder (each once; a missing one is skipped): what a
// batch written with Sync::Later calls once done. Returns "" or the first failure's reason.
std::string syncFolders(const std::vector<std::string>& folders);

// `<path>.tmp.<pid>.<random><suffix>` in the target's folder, so that rename() cannot cross
// file systems; `suffix` lets a tool that picks its format from the name (ffmpeg) still do so.
std::string temporaryPathBeside(const std::string& path, const std::string& suffix = "");

} // namespace phong
