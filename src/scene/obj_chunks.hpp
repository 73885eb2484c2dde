// The OBJ reader's parallel first pass. Consumes an OBJ file's text; produces chunks that end
// at statement boundaries and, per chunk (on any thread), its v, vt, vn and f statements as
// arrays: numbers parsed, face corners as index triples that the in-order second pass
// (obj_loader.cpp) resolves against the counts of the chunks before.
//
// Only the plain statements are read here: well-formed v/vt/vn/f, `usemtl NAME`, the ignored
// statements, blank and comment lines. Anything else in a chunk (mtllib, a `\` continuation,
// a '#' after a statement, any error or warning) marks the chunk not plain, and the second pass
// reads that chunk with the statement reader (obj_parse.hpp), exactly as a sequential read
// would: so every message, its line and its order are the sequential reader's.
#pragma once

#include "scene/assets.hpp"
#include "scene/obj_parse.hpp"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace phong::obj {

// Bytes of text per chunk unless a test asks for other sizes.
inline constexpr std::size_t kChunkBytes = std::size_t(1) << 18;

struct ChunkSpan {
    std::size_t begin = 0, end = 0; // [begin, end) of the file's text; end is after a '\n' or the file's end
};

// Splits file.text()[begin, size) into spans of about `chunkBytes`, each ending where a
// statement ends (after a line that does not continue with `\`).
std::vector<ChunkSpan> splitChunks(const FileText& file, std::size_t begin, std::size_t chunkBytes);

// One face corner as read: an index into the file's v, vt or vn list, absolute (≥ 0), or
// relative to the chunk's first element (kRelative + offset), or kAbsent. 32 bits are enough
// (a plain index has at most 9 digits: |offset| < 10^9 < 2^30) and halve the chunks' corners.
using RawIndex = std::int32_t;
inline constexpr RawIndex kAbsent = INT32_MIN;
inline constexpr RawIndex kRelative = -(RawIndex(1) << 30);

// Absolute index of `raw` given how many elements the chunks before this one defined.
inline std::size_t resolve(RawIndex raw, std::size_t before) {
    return raw >= 0 ? std::size_t(raw) : before + std::size_t(raw - kRelative);
}

struct ChunkParse {
    std::vector<char> bytes;                   // the chunk's text when read from a file (FileText::read)
    std::string_view text;                     // the chunk's text (in bytes, or a view of the file's)
    bool plain = true;                         // false: read it again with the statement reader
    std::size_t lines = 0;                     // '\n's in the chunk
    std::vector<glm::vec3> positions, normals; // normals unit length, or zero
    std::vector<glm::vec2> uvs;                // already (u, 1 − v)
    std::vector<RawIndex> corners;             // v, vt, vn per corner
    std::vector<std::uint32_t> faceEnds;       // per face: one past its last corner
    std::size_t triangles = 0;
    // The smallest count of v, vt, vn before the chunk for which every index is in range.
    std::array<std::int64_t, 3> needed{0, 0, 0};
    struct UseMaterial {
        std::size_t faces;     // faces of the chunk before it
        int line;              // 0-based, within the chunk
        std::string_view name; // in text
    };
    std::vector<UseMaterial> materials;
};

// Parses out.text into `out`'s arrays, which it clears first (they keep their memory).
void parseChunk(ChunkParse& out);

// loadObj with chunks of `chunkBytes` (tests split small files into many chunks).
std::vector<Object> loadObjChunked(const std::string& path, const LoadOptions& options, std::size_t chunkBytes);

// A vn's unit vector, or zero (for a zero or degenerate one): one function for both passes, so
// that its bits never depend on where it was inlined.
glm::vec3 unitOrZero(glm::vec3 normal);

} // namespace phong::obj
