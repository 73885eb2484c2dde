// Figure composition: panels, centred labels, the heat map and its colour scale bar.
#include "image/compose.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace phong {

namespace {

void fill(Image& image, int x0, int y0, int w, int h, glm::u8vec3 c) {
    for (int y = std::max(0, y0); y < std::min(image.height, y0 + h); ++y)
        for (int x = std::max(0, x0); x < std::min(image.width, x0 + w); ++x) {
            std::uint8_t* p = image.at(x, y);
            p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
        }
}

void blit(Image& dst, const Image& src, int x0, int y0) {
    for (int y = 0; y < src.height; ++y) std::memcpy(dst.at(x0, y0 + y), src.at(0, y), std::size_t(src.width) * 4);
}

// The text's baseline so that it sits vertically centred in a strip starting at `top`.
int baselineIn(const Font& font, int top, int height) { return top + (height + font.ascent()) / 2 - 2; }

// "0 [gradient] max LSB", centred in the footer strip.
void drawScale(Image& image, const Font& font, const FigureLayout& l, int left, int width, int top, int max) {
    std::string high = std::to_string(max) + " LSB";
    int lowWidth = font.width("0"), highWidth = font.width(high);
    int barLeft = left + 4 + lowWidth + 6, barRight = left + width - 4 - highWidth - 6;
    int baseline = baselineIn(font, top, l.footerHeight);
    font.draw(image, left + 4, baseline, "0", l.ink);
    font.draw(image, barRight + 6, baseline, high, l.ink);
    int barTop = top + l.footerHeight / 4, barHeight = l.footerHeight / 2;
    for (int x = barLeft; x < barRight; ++x)
        fill(image, x, barTop, 1, barHeight, heatColour(float(x - barLeft) / float(std::max(1, barRight - barLeft - 1))));
}

} // namespace

glm::u8vec3 heatColour(float t) {
    // Piecewise linear through these stops (an "inferno"-like ramp: dark = small, light = large).
    static constexpr std::array<std::array<float, 3>, 6> stops{{
        {0, 0, 0}, {90, 20, 140}, {200, 30, 60}, {245, 120, 20}, {250, 220, 40}, {255, 255, 255}}};
    float x = std::clamp(t, 0.0f, 1.0f) * float(stops.size() - 1);
    std::size_t i = std::min(std::size_t(x), stops.size() - 2);
    float f = x - float(i);
    glm::u8vec3 c;
    for (int k = 0; k < 3; ++k) c[k] = std::uint8_t(std::lround(stops[i][std::size_t(k)] * (1 - f) + stops[i + 1][std::size_t(k)] * f));
    return c;
}

Image heatMap(const Image& a, const Image& b, int& max) {
    if (a.width != b.width || a.height != b.height) throw std::invalid_argument("heatMap: images differ in size");
    std::vector<int> diff(std::size_t(a.width) * std::size_t(a.height));
    max = 0;
    for (std::size_t i = 0; i < diff.size(); ++i) {
        int d = 0;
        for (std::size_t k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a.pixels[4 * i + k]) - int(b.pixels[4 * i + k])));
        diff[i] = d;
        max = std::max(max, d);
    }
    Image out(a.width, a.height);
    for (std::size_t i = 0; i < diff.size(); ++i) {
        glm::u8vec3 c = heatColour(max ? float(diff[i]) / float(max) : 0.0f);
        out.pixels[4 * i] = c.r, out.pixels[4 * i + 1] = c.g, out.pixels[4 * i + 2] = c.b, out.pixels[4 * i + 3] = 255;
    }
    return out;
}

Image composeFigure(const std::vector<Panel>& panels, const FigureLayout& l) {
    if (panels.empty()) throw std::invalid_argument("composeFigure: no panels");
    const int w = panels[0].picture.width, h = panels[0].picture.height;
    for (const Panel& p : panels)
        if (p.picture.width != w || p.picture.height != h)
            throw std::invalid_argument("composeFigure: pictures differ in size");
    Image out(l.width(int(panels.size()), w), l.height(h));
    fill(out, 0, 0, out.width, out.height, l.background);
    Font font(l.fontSize);
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const Panel& p = panels[i];
        int left = l.panelLeft(int(i), w);
        int labelX = left + std::max(0, (w - font.width(p.label)) / 2); // centred, or from the left when too long
        font.draw(out, labelX, baselineIn(font, l.margin, l.labelHeight), p.label, l.ink);
        blit(out, p.picture, left, l.pictureTop());
        int footerTop = l.pictureTop() + h;
        if (p.colourScale) drawScale(out, font, l, left, w, footerTop, p.scaleMax);
        if (!p.footer.empty()) font.draw(out, left + 4, baselineIn(font, footerTop, l.footerHeight), p.footer, l.ink);
    }
    return out;
}

} // namespace phong
