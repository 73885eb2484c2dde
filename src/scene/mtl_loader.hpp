// MTL material libraries. Consumes `.mtl` files (newmtl, Ka Kd Ks Ke Ns d Tr, map_Kd map_Ks
// map_Ke with -s -o -clamp); produces the chapter's materials (ma md ms me sh, the md, ms and
// me maps, opacity), looked up by name for `usemtl`.
#pragma once

#include <phong/material.hpp>
#include <phong/texture.hpp>

#include <glm/glm.hpp>

#include <map>
#include <memory>
#include <string>
#include <utility>

namespace phong {
class LoadWarnings;
}

namespace phong::obj {

// A texture map statement: the file (resolved against the .mtl's folder; empty = none).
struct MapRef {
    std::string path;   // as written (the file name may use `\`, another machine's path, other case)
    int line = 0;       // where it was written, for errors
    bool clamp = false; // -clamp on: ClampToEdge instead of REPEAT
};

// One `newmtl` block. Its maps are only named here: they are read when an OBJ face uses the
// material (a library may name many textures that one OBJ never uses).
struct MtlEntry {
    Material material;
    MapRef diffuseMap, specularMap, emissiveMap; // map_Kd, map_Ks, map_Ke
    std::string mtlPath;
    // The maps' -s and -o (u, v), in OBJ's convention (v up): the OBJ loader bakes them into
    // the uvs of this material's object, which has one uv set for all its maps.
    glm::vec2 uvScale{1.0f}, uvOffset{0.0f};
    bool uvTransform = false;
};

using MaterialLibrary = std::map<std::string, MtlEntry, std::less<>>;

// Adds the materials of the .mtl file holding `text` to `library`. A name defined twice (in
// this file or an earlier one) is an error: which one an OBJ meant would be a guess. Options
// phong has no use for, and a UTF-8 byte-order mark, are warnings.
void parseMtl(const std::string& path, std::string text, MaterialLibrary& library, LoadWarnings& warnings);

// Maps by path and wrap, so that materials sharing a texture share one mip chain.
using TextureCache = std::map<std::pair<std::string, bool>, std::shared_ptr<const Texture>>;

// The entry's Material with its maps read (readImage, then Texture::fromImage). A map whose
// file cannot be found (texture_path.hpp) is left out with a warning; one that is found
// under another name is a warning too; a damaged image is an error.
Material resolveMaterial(const MtlEntry& entry, TextureCache& cache, LoadWarnings& warnings);

} // namespace phong::obj
