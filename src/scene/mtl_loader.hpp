// MTL material libraries. Consumes `.mtl` files (newmtl, Ka Kd Ks Ke Ns map_Kd); produces the
// chapter's materials (ma md ms me sh + md's colour map), looked up by name for `usemtl`.
#pragma once

#include <phong/material.hpp>
#include <phong/texture.hpp>

#include <map>
#include <memory>
#include <string>

namespace phong::obj {

// One `newmtl` block. Its colour map is only named here: it is read when an OBJ face uses the
// material (a library may name many textures that one OBJ never uses).
struct MtlEntry {
    Material material;
    std::string mapPath; // map_Kd, resolved against the .mtl's folder; empty = none
    std::string mtlPath; // where map_Kd was written, for errors
    int mapLine = 0;
};

using MaterialLibrary = std::map<std::string, MtlEntry, std::less<>>;

// Adds the materials of the .mtl file holding `text` to `library`. A name defined twice (in
// this file or an earlier one) is an error: which one an OBJ meant would be a guess.
void parseMtl(const std::string& path, std::string text, MaterialLibrary& library);

// Colour maps by path, so that materials sharing a texture share one mip chain.
using TextureCache = std::map<std::string, std::shared_ptr<const Texture>>;

// The entry's Material with its colour map read (readImage, then Texture::fromImage).
Material resolveMaterial(const MtlEntry& entry, TextureCache& cache);

} // namespace phong::obj
