// Composition of figures like the chapter's slides: renders side by side in labelled panels,
// and a difference heat map with its colour scale — what `phong compare` writes.
//
// Consumes: RGBA8 renders of one size, their labels.
// Produces: one RGBA8 Image: a margin, then panels left to right, each a label strip, the
//           picture and a footer strip (the heat map's colour scale; empty for the others).
#pragma once

#include "image/text.hpp"

#include <phong/image.hpp>

#include <string>
#include <vector>

namespace phong {

// Where things are in a composed figure, so that tests can find the label strips.
struct FigureLayout {
    int margin = 8;        // around and between panels, pixels
    int labelHeight = 26;  // strip above each picture
    int footerHeight = 26; // strip below each picture
    int fontSize = 15;     // pixels (FreeType's pixel size)
    glm::u8vec3 background{32, 32, 32};
    glm::u8vec3 ink{235, 235, 235};

    int panelLeft(int panel, int pictureWidth) const { return margin + panel * (pictureWidth + margin); }
    int pictureTop() const { return margin + labelHeight; }
    int width(int panels, int pictureWidth) const { return margin + panels * (pictureWidth + margin); }
    int height(int pictureHeight) const { return 2 * margin + labelHeight + pictureHeight + footerHeight; }
};

struct Panel {
    Image picture;
    std::string label;
    std::string footer; // drawn left-aligned in the footer strip ("" = none)
    bool colourScale = false; // draw the heat map's scale bar in the footer, from 0 to `scaleMax`
    int scaleMax = 0;
};

// Every picture must have the same size (throws std::invalid_argument otherwise).
Image composeFigure(const std::vector<Panel>& panels, const FigureLayout& layout = {});

// The heat map's colours: t in [0, 1] → black, violet, red, orange, yellow, white.
glm::u8vec3 heatColour(float t);

// |a − b| per pixel (the largest RGB channel difference), scaled so that `max` is white.
// `max` receives the largest difference (0 when equal: then the map is black).
Image heatMap(const Image& a, const Image& b, int& max);

} // namespace phong
