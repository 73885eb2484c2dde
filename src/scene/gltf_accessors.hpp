// glTF accessors: Consumes an accessor index; validates it against its buffer view and
// buffer (bounds, stride, alignment, overflow) and only then produces its elements as
// floats (positions, normals, uvs) or 32-bit indices.
#pragma once

#include "scene/gltf_document.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace phong::gltf {

// The component types a caller accepts (glTF's GL enums).
enum ComponentType : int {
    Byte = 5120, UnsignedByte = 5121, Short = 5122, UnsignedShort = 5123, UnsignedInt = 5125, Float = 5126
};

// `components` floats per element. Float components as they are; normalized integer ones
// mapped to [0, 1] (or [−1, 1]); `allowed` lists the accepted types, `normalized` integers only.
std::vector<float> readFloats(GltfDocument& doc, const json::Value& ref, int components,
                              std::initializer_list<int> allowed);
std::vector<glm::vec3> readVec3(GltfDocument& doc, const json::Value& ref); // FLOAT VEC3
std::vector<glm::vec2> readUv(GltfDocument& doc, const json::Value& ref);   // FLOAT or normalized UBYTE/USHORT VEC2
// COLOR_0: FLOAT or normalized UBYTE/USHORT, VEC3 or VEC4 (alpha read, checked and dropped:
// phong draws opaque); a float component below 0 is an error.
std::vector<glm::vec3> readColours(GltfDocument& doc, const json::Value& ref);
// UNSIGNED_BYTE/SHORT/INT SCALAR, each checked < vertexCount.
std::vector<std::uint32_t> readIndices(GltfDocument& doc, const json::Value& ref, std::size_t vertexCount);

// The elements of a bufferView (images): offset and length checked against the buffer.
Bytes readBufferView(GltfDocument& doc, const json::Value& ref);

// a · b and a + b, or an inputError at `where` if the result does not fit in size_t.
std::size_t checkedMul(std::size_t a, std::size_t b, const json::Value& where);
std::size_t checkedAdd(std::size_t a, std::size_t b, const json::Value& where);

} // namespace phong::gltf
