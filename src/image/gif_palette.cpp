// Median cut and the mapping to its palette (gif_palette.hpp).
#include "image/gif_palette.hpp"

#include <algorithm>
#include <limits>

namespace phong {

namespace {

constexpr int kCells = 32 * 32 * 32; // 5 bits per channel

int cellOf(int r, int g, int b) { return (r >> 3) << 10 | (g >> 3) << 5 | (b >> 3); }

struct Cell {
    std::uint64_t count = 0;
    std::array<std::uint64_t, 3> sum{}; // of the 8-bit values that fell in it
    std::array<double, 3> mean() const {
        return {double(sum[0]) / double(count), double(sum[1]) / double(count), double(sum[2]) / double(count)};
    }
};

struct Box {
    std::vector<int> cells; // indices of non-empty cells
    double error = 0.0;     // Σ count · |colour − box mean|²
    int axis = 0;           // the widest channel
};

void measure(Box& box, const std::vector<Cell>& histogram) {
    std::array<double, 3> total{}, lo{255, 255, 255}, hi{0, 0, 0};
    double n = 0;
    for (int c : box.cells) {
        auto m = histogram[std::size_t(c)].mean();
        double w = double(histogram[std::size_t(c)].count);
        for (std::size_t k = 0; k < 3; ++k) {
            total[k] += w * m[k];
            lo[k] = std::min(lo[k], m[k]);
            hi[k] = std::max(hi[k], m[k]);
        }
        n += w;
    }
    box.error = 0.0;
    for (int c : box.cells) {
        auto m = histogram[std::size_t(c)].mean();
        for (std::size_t k = 0; k < 3; ++k) {
            double d = m[k] - total[k] / n;
            box.error += double(histogram[std::size_t(c)].count) * d * d;
        }
    }
    double widest = -1;
    for (int k = 0; k < 3; ++k)
        if (hi[std::size_t(k)] - lo[std::size_t(k)] > widest)
            widest = hi[std::size_t(k)] - lo[std::size_t(k)], box.axis = k;
}

// Splits at the count-weighted median of the widest channel; false when it cannot be split.
bool split(Box& box, Box& other, const std::vector<Cell>& histogram) {
    if (box.cells.size() < 2) return false;
    std::size_t axis = std::size_t(box.axis);
    std::sort(box.cells.begin(), box.cells.end(), [&](int a, int b) {
        return histogram[std::size_t(a)].mean()[axis] < histogram[std::size_t(b)].mean()[axis];
    });
    std::uint64_t total = 0, running = 0;
    for (int c : box.cells) total += histogram[std::size_t(c)].count;
    std::size_t at = 1;
    for (; at < box.cells.size(); ++at) {
        running += histogram[std::size_t(box.cells[at - 1])].count;
        if (2 * running >= total) break;
    }
    at = std::min(at, box.cells.size() - 1);
    other.cells.assign(box.cells.begin() + std::ptrdiff_t(at), box.cells.end());
    box.cells.resize(at);
    measure(box, histogram);
    measure(other, histogram);
    return true;
}

std::array<std::uint8_t, 3> averageOf(const Box& box, const std::vector<Cell>& histogram) {
    std::array<std::uint64_t, 3> sum{};
    std::uint64_t n = 0;
    for (int c : box.cells) {
        for (std::size_t k = 0; k < 3; ++k) sum[k] += histogram[std::size_t(c)].sum[k];
        n += histogram[std::size_t(c)].count;
    }
    return {std::uint8_t((sum[0] + n / 2) / n), std::uint8_t((sum[1] + n / 2) / n), std::uint8_t((sum[2] + n / 2) / n)};
}

int searchNearest(const GifPalette& palette, int r, int g, int b) {
    int best = 0, bestDistance = std::numeric_limits<int>::max();
    for (std::size_t i = 0; i < palette.colours.size(); ++i) {
        const auto& c = palette.colours[i];
        int dr = r - c[0], dg = g - c[1], db = b - c[2];
        int d = dr * dr + dg * dg + db * db;
        if (d < bestDistance) bestDistance = d, best = int(i);
    }
    return best;
}

// The nearest entry, remembered per 24-bit colour: a frame has few distinct colours.
std::uint8_t nearestColour(GifPalette& palette, int r, int g, int b) {
    std::int16_t& known = palette.nearest[std::size_t(r << 16 | g << 8 | b)];
    if (known < 0) known = std::int16_t(searchNearest(palette, r, g, b));
    return std::uint8_t(known);
}

} // namespace

GifPalette medianCutPalette(std::span<const Image> frames, int maxColours) {
    std::vector<Cell> histogram(kCells);
    for (const Image& frame : frames)
        for (std::size_t i = 0; i + 3 < frame.pixels.size(); i += 4) {
            const std::uint8_t* p = &frame.pixels[i];
            Cell& cell = histogram[std::size_t(cellOf(p[0], p[1], p[2]))];
            ++cell.count;
            for (std::size_t k = 0; k < 3; ++k) cell.sum[k] += p[k];
        }
    std::vector<Box> boxes(1);
    for (int c = 0; c < kCells; ++c)
        if (histogram[std::size_t(c)].count) boxes[0].cells.push_back(c);
    GifPalette palette;
    if (boxes[0].cells.empty()) boxes[0].cells.push_back(0), histogram[0].count = 1; // no pixels: one black entry
    measure(boxes[0], histogram);
    while (int(boxes.size()) < std::clamp(maxColours, 2, 256)) {
        auto worst = std::max_element(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) {
            return (a.cells.size() > 1 ? a.error : -1.0) < (b.cells.size() > 1 ? b.error : -1.0);
        });
        Box other;
        if (!split(*worst, other, histogram)) break;
        boxes.push_back(std::move(other));
    }
    for (const Box& box : boxes) palette.colours.push_back(averageOf(box, histogram));
    palette.nearest.assign(std::size_t(1) << 24, -1);
    return palette;
}

std::vector<std::uint8_t> mapToPalette(const Image& frame, GifPalette& palette, bool dither) {
    std::size_t w = std::size_t(frame.width), h = std::size_t(frame.height);
    std::vector<std::uint8_t> indices(w * h);
    if (!dither) {
        for (std::size_t i = 0; i < indices.size(); ++i) {
            const std::uint8_t* p = &frame.pixels[4 * i];
            indices[i] = nearestColour(palette, p[0], p[1], p[2]);
        }
        return indices;
    }
    // Floyd–Steinberg: 7/16 right, 3/16 below left, 5/16 below, 1/16 below right.
    std::vector<std::array<float, 3>> row(w + 2), next(w + 2);
    for (std::size_t y = 0; y < h; ++y) {
        std::fill(next.begin(), next.end(), std::array<float, 3>{});
        for (std::size_t x = 0; x < w; ++x) {
            const std::uint8_t* p = frame.at(int(x), int(y));
            int v[3];
            for (std::size_t k = 0; k < 3; ++k) v[k] = std::clamp(int(float(p[k]) + row[x + 1][k] + 0.5f), 0, 255);
            std::uint8_t index = nearestColour(palette, v[0], v[1], v[2]);
            indices[y * w + x] = index;
            for (std::size_t k = 0; k < 3; ++k) {
                float e = float(v[k] - palette.colours[index][k]);
                row[x + 2][k] += e * 7 / 16, next[x][k] += e * 3 / 16, next[x + 1][k] += e * 5 / 16,
                    next[x + 2][k] += e / 16;
            }
        }
        std::swap(row, next);
    }
    return indices;
}

} // namespace phong
