// GIF: palette mapping, giflib encoding into memory (then one atomic write), and decoding.
#include "image/gif.hpp"

#include "image/atomic_file.hpp"
#include "image/gif_palette.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <gif_lib.h>
#include <stdexcept>

namespace phong {

namespace {

ColorMapObject* makePalette(const GifPalette& palette) {
    ColorMapObject* map = GifMakeMapObject(256, nullptr); // giflib wants a power of two
    if (!map) throw std::bad_alloc();
    for (int i = 0; i < 256; ++i) {
        const auto& c = palette.colours[std::min<std::size_t>(std::size_t(i), palette.colours.size() - 1)];
        map->Colors[i] = {c[0], c[1], c[2]};
    }
    return map;
}

int appendBytes(GifFileType* gif, const GifByteType* data, int length) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(gif->UserData);
    out->insert(out->end(), data, data + length);
    return length;
}

struct MemoryInput {
    const std::vector<std::uint8_t>* bytes;
    std::size_t at = 0;
};

int readBytes(GifFileType* gif, GifByteType* data, int length) {
    auto* in = static_cast<MemoryInput*>(gif->UserData);
    std::size_t n = std::min(std::size_t(length), in->bytes->size() - in->at);
    std::memcpy(data, in->bytes->data() + in->at, n);
    in->at += n;
    return int(n);
}

// The NETSCAPE2.0 application extension: loop forever (count 0).
bool putLoopExtension(GifFileType* gif) {
    static const GifByteType app[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
    static const GifByteType loop[] = {1, 0, 0};
    return EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_OK &&
           EGifPutExtensionBlock(gif, sizeof app, app) == GIF_OK && EGifPutExtensionBlock(gif, sizeof loop, loop) == GIF_OK &&
           EGifPutExtensionTrailer(gif) == GIF_OK;
}

bool putFrame(GifFileType* gif, std::vector<std::uint8_t>& pixels, int width, int height, int delay) {
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSE_DO_NOT;
    gcb.DelayTime = delay;
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType ext[4];
    std::size_t n = EGifGCBToExtension(&gcb, ext);
    if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, int(n), ext) != GIF_OK) return false;
    if (EGifPutImageDesc(gif, 0, 0, width, height, false, nullptr) != GIF_OK) return false;
    for (int y = 0; y < height; ++y)
        if (EGifPutLine(gif, pixels.data() + std::size_t(y) * std::size_t(width), width) != GIF_OK) return false;
    return true;
}

} // namespace

int gifDelayFor(double fps) { return std::max(2, int(std::lround(100.0 / fps))); }

GifWriter::GifWriter(int width, int height, int delayCentiseconds, bool dither)
    : width_(width), height_(height), delay_(std::max(2, delayCentiseconds)), dither_(dither) {}

GifWriter::~GifWriter() = default;

void GifWriter::addFrame(const Image& frame) {
    if (frame.width != width_ || frame.height != height_) throw std::invalid_argument("GifWriter: frame size differs");
    frames_.push_back(frame);
}

void GifWriter::finish(const std::string& path) {
    // Everything that may throw happens before giflib holds anything.
    GifPalette colours = medianCutPalette(frames_);
    std::vector<std::vector<std::uint8_t>> indices;
    for (const Image& frame : frames_) indices.push_back(mapToPalette(frame, colours, dither_));
    std::vector<std::uint8_t> bytes;
    ColorMapObject* palette = makePalette(colours);
    int error = 0;
    GifFileType* gif = EGifOpen(&bytes, appendBytes, &error);
    if (!gif) {
        GifFreeMapObject(palette);
        throw backendError("cannot write GIF '" + path + "': " + GifErrorString(error));
    }
    EGifSetGifVersion(gif, true); // GIF89a: delays and looping
    bool ok = EGifPutScreenDesc(gif, width_, height_, 8, 0, palette) == GIF_OK && putLoopExtension(gif);
    for (std::size_t i = 0; ok && i < indices.size(); ++i) ok = putFrame(gif, indices[i], width_, height_, delay_);
    std::string reason = ok ? "" : GifErrorString(gif->Error);
    GifFreeMapObject(palette);
    if (EGifCloseFile(gif, &error) != GIF_OK && reason.empty()) reason = GifErrorString(error);
    if (!reason.empty()) throw backendError("cannot write GIF '" + path + "': " + reason);
    writeFileAtomically(path, bytes, "GIF");
}

namespace {

Image decodeFrame(const GifFileType* gif, const SavedImage& saved) {
    const ColorMapObject* map = saved.ImageDesc.ColorMap ? saved.ImageDesc.ColorMap : gif->SColorMap;
    Image image(gif->SWidth, gif->SHeight);
    const GifImageDesc& d = saved.ImageDesc;
    for (int y = 0; y < d.Height; ++y)
        for (int x = 0; x < d.Width; ++x) {
            int px = d.Left + x, py = d.Top + y;
            if (px >= image.width || py >= image.height || !map) continue;
            GifByteType index = saved.RasterBits[std::size_t(y) * std::size_t(d.Width) + std::size_t(x)];
            const GifColorType& c = map->Colors[std::min<int>(index, map->ColorCount - 1)];
            std::uint8_t* p = image.at(px, py);
            p[0] = c.Red, p[1] = c.Green, p[2] = c.Blue, p[3] = 255;
        }
    return image;
}

} // namespace

GifAnimation readGif(const std::string& path) {
    std::vector<std::uint8_t> bytes;
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
        std::uint8_t buffer[65536];
        for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) bytes.insert(bytes.end(), buffer, buffer + n);
        std::fclose(f);
    } else {
        throw inputError(path, 0, "cannot open");
    }
    MemoryInput input{&bytes};
    int error = 0;
    GifFileType* gif = DGifOpen(&input, readBytes, &error);
    if (!gif) throw inputError(path, 0, std::string("not a GIF: ") + GifErrorString(error));
    if (DGifSlurp(gif) != GIF_OK) {
        std::string reason = GifErrorString(gif->Error);
        DGifCloseFile(gif, &error);
        throw inputError(path, 0, "invalid GIF: " + reason);
    }
    GifAnimation out{gif->SWidth, gif->SHeight, {}, {}, false};
    for (int i = 0; i < gif->ImageCount; ++i) {
        const SavedImage& saved = gif->SavedImages[i];
        out.frames.push_back(decodeFrame(gif, saved));
        GraphicsControlBlock gcb{};
        out.delays.push_back(DGifSavedExtensionToGCB(gif, i, &gcb) == GIF_OK ? gcb.DelayTime : 0);
        for (int e = 0; e < saved.ExtensionBlockCount; ++e)
            if (saved.ExtensionBlocks[e].Function == APPLICATION_EXT_FUNC_CODE && saved.ExtensionBlocks[e].ByteCount == 11 &&
                std::memcmp(saved.ExtensionBlocks[e].Bytes, "NETSCAPE2.0", 11) == 0)
                out.loops = true;
    }
    DGifCloseFile(gif, &error);
    return out;
}

} // namespace phong
