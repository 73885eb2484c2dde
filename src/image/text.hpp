// Text for figures: FreeType renders a line of UTF-8 with Debian's DejaVu Sans
// (fonts-dejavu-core) into an Image, anti-aliased, for the labels of `phong compare`.
//
// Consumes: a UTF-8 string, a pixel size and a colour.
// Produces: covered pixels blended over an existing RGBA8 Image (alpha left as it is).
#pragma once

#include <phong/image.hpp>

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <string_view>

namespace phong {

inline constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

class Font {
public:
    // Throws backendError (exit 4) naming the file and the package when the font is missing.
    explicit Font(int pixelSize, const std::string& path = kDefaultFont);
    ~Font();
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    int ascent() const;     // pixels above the baseline
    int lineHeight() const; // baseline to baseline
    int width(std::string_view utf8) const; // advance of the whole line, pixels

    // Draws with the baseline's left end at (x, baseline), clipped to the image.
    void draw(Image& image, int x, int baseline, std::string_view utf8, glm::u8vec3 colour) const;

private:
    struct Face;
    std::unique_ptr<Face> face_;
};

} // namespace phong
