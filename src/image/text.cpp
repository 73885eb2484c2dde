// Text through FreeType: one face per Font, glyphs rendered as 8-bit coverage and blended.
#include "image/text.hpp"

#include <phong/error.hpp>

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdint>
#include <vector>

namespace phong {

struct Font::Face {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    ~Face() {
        if (face) FT_Done_Face(face);
        if (library) FT_Done_FreeType(library);
    }
};

namespace {

// UTF-8 → code points; a malformed byte stands for itself (labels are ours, not untrusted).
std::vector<char32_t> decodeUtf8(std::string_view s) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < s.size();) {
        unsigned char c = static_cast<unsigned char>(s[i]);
        int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
        char32_t cp = extra == 0 ? c : char32_t(c & (0x3F >> extra));
        if (i + std::size_t(extra) >= s.size()) extra = 0, cp = c; // truncated sequence
        for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + std::size_t(k)]) & 0x3F);
        out.push_back(cp);
        i += std::size_t(extra) + 1;
    }
    return out;
}

void blend(Image& image, const FT_Bitmap& bitmap, int left, int top, glm::u8vec3 colour) {
    for (unsigned row = 0; row < bitmap.rows; ++row) {
        int y = top + int(row);
        if (y < 0 || y >= image.height) continue;
        for (unsigned col = 0; col < bitmap.width; ++col) {
            int x = left + int(col);
            if (x < 0 || x >= image.width) continue;
            unsigned coverage = bitmap.buffer[std::ptrdiff_t(row) * bitmap.pitch + col];
            std::uint8_t* p = image.at(x, y);
            for (int i = 0; i < 3; ++i) p[i] = std::uint8_t((p[i] * (255 - coverage) + colour[i] * coverage + 127) / 255);
        }
    }
}

} // namespace

Font::Font(int pixelSize, const std::string& path) : face_(std::make_unique<Face>()) {
    if (FT_Init_FreeType(&face_->library) != 0) throw backendError("FreeType: cannot initialise");
    if (FT_New_Face(face_->library, path.c_str(), 0, &face_->face) != 0)
        throw backendError("cannot load font '" + path + "' (Debian: apt-get install fonts-dejavu-core)");
    FT_Set_Pixel_Sizes(face_->face, 0, FT_UInt(pixelSize));
}

Font::~Font() = default;

int Font::ascent() const { return int(face_->face->size->metrics.ascender >> 6); }
int Font::lineHeight() const { return int(face_->face->size->metrics.height >> 6); }

int Font::width(std::string_view utf8) const {
    long advance = 0; // 26.6 fixed point
    for (char32_t cp : decodeUtf8(utf8))
        if (FT_Load_Char(face_->face, cp, FT_LOAD_DEFAULT) == 0) advance += face_->face->glyph->advance.x;
    return int((advance + 63) >> 6);
}

void Font::draw(Image& image, int x, int baseline, std::string_view utf8, glm::u8vec3 colour) const {
    long pen = long(x) << 6;
    for (char32_t cp : decodeUtf8(utf8)) {
        if (FT_Load_Char(face_->face, cp, FT_LOAD_RENDER) != 0) continue; // a missing glyph leaves a gap
        FT_GlyphSlot g = face_->face->glyph;
        blend(image, g->bitmap, int(pen >> 6) + g->bitmap_left, baseline - g->bitmap_top, colour);
        pen += g->advance.x;
    }
}

} // namespace phong
