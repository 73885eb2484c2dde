// glTF accessors (see gltf_accessors.hpp). What is checked before a byte is read, each with
// its own message (glTF 2.0 §3.6.2):
//   view:      byteOffset + byteLength ≤ buffer.byteLength; byteStride in [4, 252], a multiple of 4
//   accessor:  count ≥ 1; byteOffset a multiple of the component size, and so is the view's
//              offset + it; stride ≥ element size;
//              byteOffset + stride·(count − 1) + element size ≤ view.byteLength
// Sparse accessors (§3.6.2.3; exporters write them for morph targets): count in [1, count];
// indices UNSIGNED_BYTE/SHORT/INT, strictly increasing and < count; indices and values are
// tightly packed blocks whose byteOffset + size fits their bufferView, aligned like above.

#include "scene/gltf_accessors.hpp"

#include <phong/limits.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace phong::gltf {
namespace {

std::size_t componentBytes(int type) {
    switch (type) {
    case Byte:
    case UnsignedByte:
        return 1;
    case Short:
    case UnsignedShort:
        return 2;
    case UnsignedInt:
    case Float:
        return 4;
    default:
        return 0;
    }
}

std::string typeName(int components) { return components == 1 ? "SCALAR" : "VEC" + std::to_string(components); }

int componentsOf(const json::Value& type) {
    std::string t = type.string();
    if (t == "SCALAR") return 1;
    if (t == "VEC2" || t == "VEC3" || t == "VEC4") return t[3] - '0';
    if (t == "MAT2" || t == "MAT3" || t == "MAT4") return (t[3] - '0') * (t[3] - '0');
    throw type.error("unknown accessor type '" + t + "'");
}

template <class T> T load(const std::uint8_t* p) {
    T value;
    std::memcpy(&value, p, sizeof value);
    return value;
}

// A sparse accessor's substitutions: element indices[i] is replaced by values[i].
struct Sparse {
    std::vector<std::uint32_t> indices;
    const std::uint8_t* values = nullptr; // tightly packed elements of the accessor's type
};

// A validated accessor: `count` elements of `components` components, `stride` bytes apart.
struct View {
    const std::uint8_t* data = nullptr; // first element; null = all zeros (no bufferView)
    std::size_t count = 0, stride = 0;
    int componentType = 0;
    bool normalized = false;
    std::size_t element = 0; // bytes
    Sparse sparse;
};

struct ViewRange {
    const Bytes* buffer;
    std::size_t offset, length, stride; // stride 0 = tightly packed
};

ViewRange bufferViewRange(GltfDocument& doc, const json::Value& ref) {
    std::size_t index = ref.indexBelow(doc.count("bufferViews"), "bufferViews");
    json::Value v = doc.item("bufferViews", index);
    std::size_t bufferIndex = v.get("buffer").indexBelow(doc.count("buffers"), "buffers");
    std::size_t offset = v.find("byteOffset") ? v.get("byteOffset").index() : 0;
    std::size_t length = v.get("byteLength").index();
    if (length == 0) throw v.get("byteLength").error("expected an integer ≥ 1");
    std::size_t stride = 0;
    if (std::optional<json::Value> s = v.find("byteStride")) {
        stride = s->index();
        if (stride < 4 || stride > 252 || stride % 4 != 0) throw s->error("expected a multiple of 4 in [4, 252]");
    }
    const Bytes& buffer = doc.buffer(bufferIndex);
    if (checkedAdd(offset, length, v) > buffer.size())
        throw v.error("byteOffset " + std::to_string(offset) + " + byteLength " + std::to_string(length) +
                      " is past the end of buffer " + std::to_string(bufferIndex) + " (" +
                      std::to_string(buffer.size()) + " bytes)");
    return {&buffer, offset, length, stride};
}

// A sparse block (`indices` or `values`): `bytes` bytes at byteOffset in its bufferView.
const std::uint8_t* sparseBlock(GltfDocument& doc, const json::Value& block, std::size_t bytes, std::size_t size) {
    block.expectObject();
    ViewRange range = bufferViewRange(doc, block.get("bufferView"));
    std::size_t offset = block.find("byteOffset") ? block.get("byteOffset").index() : 0;
    if (offset % size != 0 || (range.offset + offset) % size != 0)
        throw block.error("byteOffset is not aligned to its " + std::to_string(size) + "-byte components");
    if (checkedAdd(offset, bytes, block) > range.length)
        throw block.error("reads " + std::to_string(offset + bytes) + " bytes, past the end of its bufferView (" +
                          std::to_string(range.length) + " bytes)");
    return range.buffer->data() + range.offset + offset;
}

Sparse readSparse(GltfDocument& doc, const json::Value& sparse, std::size_t accessorCount, std::size_t element,
                  std::size_t componentSize) {
    sparse.expectObject();
    json::Value countValue = sparse.get("count");
    std::size_t count = countValue.index();
    if (count == 0 || count > accessorCount)
        throw countValue.error("expected an integer in [1, " + std::to_string(accessorCount) +
                               "] (the accessor's count)");
    json::Value indices = sparse.get("indices").expectObject();
    json::Value type = indices.get("componentType");
    int indexType = int(type.index());
    if (indexType != UnsignedByte && indexType != UnsignedShort && indexType != UnsignedInt)
        throw type.error("expected 5121, 5123 or 5125 (unsigned indices)");
    std::size_t size = componentBytes(indexType);
    const std::uint8_t* p = sparseBlock(doc, indices, checkedMul(count, size, indices), size);
    Sparse out;
    out.indices.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint8_t* q = p + i * size;
        std::uint32_t k = size == 1   ? load<std::uint8_t>(q)
                          : size == 2 ? load<std::uint16_t>(q)
                                      : load<std::uint32_t>(q);
        if (k >= accessorCount || (i > 0 && k <= out.indices[i - 1]))
            throw indices.error("index " + std::to_string(k) + " (element " + std::to_string(i) +
                                ") is not increasing or not below the accessor's count " +
                                std::to_string(accessorCount));
        out.indices[i] = k;
    }
    out.values = sparseBlock(doc, sparse.get("values"), checkedMul(count, element, sparse), componentSize);
    return out;
}

View validated(GltfDocument& doc, const json::Value& ref, int components, std::initializer_list<int> allowed) {
    std::size_t index = ref.indexBelow(doc.count("accessors"), "accessors");
    json::Value a = doc.item("accessors", index);
    View view;
    json::Value type = a.get("componentType");
    view.componentType = int(type.index());
    std::size_t size = componentBytes(view.componentType);
    if (size == 0) throw type.error("unknown componentType " + std::to_string(view.componentType));
    if (std::find(allowed.begin(), allowed.end(), view.componentType) == allowed.end())
        throw type.error("componentType " + std::to_string(view.componentType) + " is not allowed here");
    if (int got = componentsOf(a.get("type")); got != components)
        throw a.get("type").error("expected " + typeName(components) + ", got '" + a.get("type").string() + "'");
    view.normalized = a.find("normalized") && a.get("normalized").boolean();
    view.count = a.get("count").index();
    if (view.count == 0) throw a.get("count").error("expected an integer ≥ 1");
    if (view.count > kMaxIndices) // an accessor without a bufferView costs no file bytes
        throw a.get("count").error("over the limit of " + std::to_string(kMaxIndices) + " elements (kMaxIndices)");
    std::size_t element = checkedMul(size, std::size_t(components), a);
    view.element = element;
    if (std::optional<json::Value> sparse = a.find("sparse"))
        view.sparse = readSparse(doc, *sparse, view.count, element, size);
    std::optional<json::Value> viewRef = a.find("bufferView");
    if (!viewRef) return view; // glTF: an accessor without a bufferView is all zeros (before sparse)
    std::size_t offset = a.find("byteOffset") ? a.get("byteOffset").index() : 0;
    ViewRange range = bufferViewRange(doc, *viewRef);
    view.stride = range.stride ? range.stride : element;
    if (offset % size != 0 || (range.offset + offset) % size != 0)
        throw a.error("byteOffset is not aligned to its " + std::to_string(size) + "-byte components");
    if (view.stride < element)
        throw a.error("byteStride " + std::to_string(view.stride) + " is smaller than an element (" +
                      std::to_string(element) + " bytes)");
    std::size_t end = checkedAdd(checkedAdd(offset, checkedMul(view.stride, view.count - 1, a), a), element, a);
    if (end > range.length)
        throw a.error("reads " + std::to_string(end) + " bytes, past the end of its bufferView (" +
                      std::to_string(range.length) + " bytes)");
    view.data = range.buffer->data() + range.offset + offset;
    return view;
}

float component(const View& v, const std::uint8_t* p) {
    switch (v.componentType) {
    case Float:
        return load<float>(p);
    case UnsignedByte:
        return v.normalized ? load<std::uint8_t>(p) / 255.0f : load<std::uint8_t>(p);
    case UnsignedShort:
        return v.normalized ? load<std::uint16_t>(p) / 65535.0f : load<std::uint16_t>(p);
    case Byte:
        return v.normalized ? std::max(load<std::int8_t>(p) / 127.0f, -1.0f) : load<std::int8_t>(p);
    case Short:
        return v.normalized ? std::max(load<std::int16_t>(p) / 32767.0f, -1.0f) : load<std::int16_t>(p);
    default:
        return float(load<std::uint32_t>(p));
    }
}

} // namespace

std::size_t checkedMul(std::size_t a, std::size_t b, const json::Value& where) {
    if (b != 0 && a > std::numeric_limits<std::size_t>::max() / b) throw where.error("size overflows");
    return a * b;
}

std::size_t checkedAdd(std::size_t a, std::size_t b, const json::Value& where) {
    if (a > std::numeric_limits<std::size_t>::max() - b) throw where.error("size overflows");
    return a + b;
}

std::vector<float> readFloats(GltfDocument& doc, const json::Value& ref, int components,
                              std::initializer_list<int> allowed) {
    View v = validated(doc, ref, components, allowed);
    if (v.componentType != Float && !v.normalized)
        throw ref.error("accessor " + std::to_string(ref.index()) + " must be normalized (integer components)");
    std::vector<float> out(checkedMul(v.count, std::size_t(components), ref), 0.0f);
    std::size_t size = componentBytes(v.componentType);
    auto put = [&](std::size_t i, const std::uint8_t* element) {
        for (int c = 0; c < components; ++c) {
            float x = component(v, element + std::size_t(c) * size);
            if (!std::isfinite(x))
                throw ref.error("accessor " + std::to_string(ref.index()) + " holds a non-finite number");
            out[i * std::size_t(components) + std::size_t(c)] = x;
        }
    };
    for (std::size_t i = 0; v.data && i < v.count; ++i) put(i, v.data + i * v.stride);
    for (std::size_t j = 0; j < v.sparse.indices.size(); ++j) put(v.sparse.indices[j], v.sparse.values + j * v.element);
    return out;
}

std::vector<glm::vec3> readVec3(GltfDocument& doc, const json::Value& ref) {
    std::vector<float> f = readFloats(doc, ref, 3, {Float});
    std::vector<glm::vec3> out(f.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
    return out;
}

std::vector<glm::vec2> readUv(GltfDocument& doc, const json::Value& ref) {
    std::vector<float> f = readFloats(doc, ref, 2, {Float, UnsignedByte, UnsignedShort});
    std::vector<glm::vec2> out(f.size() / 2);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {f[2 * i], f[2 * i + 1]};
    return out;
}

std::vector<glm::vec3> readColours(GltfDocument& doc, const json::Value& ref) {
    json::Value type = doc.item("accessors", ref.indexBelow(doc.count("accessors"), "accessors")).get("type");
    const std::string name = type.string();
    if (name != "VEC3" && name != "VEC4") throw type.error("COLOR_0 must be VEC3 or VEC4, got '" + name + "'");
    const std::size_t k = name == "VEC4" ? 4 : 3;
    std::vector<float> f = readFloats(doc, ref, int(k), {Float, UnsignedByte, UnsignedShort});
    if (*std::min_element(f.begin(), f.end()) < 0.0f)
        throw ref.error("accessor " + std::to_string(ref.index()) + " (COLOR_0) holds a colour below 0");
    std::vector<glm::vec3> out(f.size() / k);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {f[k * i], f[k * i + 1], f[k * i + 2]};
    return out;
}

std::vector<std::uint32_t> readIndices(GltfDocument& doc, const json::Value& ref, std::size_t vertexCount) {
    View v = validated(doc, ref, 1, {UnsignedByte, UnsignedShort, UnsignedInt});
    if (v.normalized) throw ref.error("index accessor must not be normalized");
    std::vector<std::uint32_t> out(v.count, 0);
    auto index = [&](const std::uint8_t* p) -> std::uint32_t {
        return v.componentType == UnsignedByte    ? load<std::uint8_t>(p)
               : v.componentType == UnsignedShort ? load<std::uint16_t>(p)
                                                  : load<std::uint32_t>(p);
    };
    for (std::size_t i = 0; v.data && i < v.count; ++i) out[i] = index(v.data + i * v.stride);
    for (std::size_t j = 0; j < v.sparse.indices.size(); ++j)
        out[v.sparse.indices[j]] = index(v.sparse.values + j * v.element);
    for (std::size_t i = 0; i < out.size(); ++i)
        if (out[i] >= vertexCount)
            throw ref.error("index " + std::to_string(out[i]) + " (element " + std::to_string(i) +
                            ") is past the vertex count " + std::to_string(vertexCount));
    return out;
}

Bytes readBufferView(GltfDocument& doc, const json::Value& ref) {
    ViewRange range = bufferViewRange(doc, ref);
    auto first = range.buffer->begin() + std::ptrdiff_t(range.offset);
    return Bytes(first, first + std::ptrdiff_t(range.length));
}

} // namespace phong::gltf
