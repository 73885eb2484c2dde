// EXR through OpenEXR's C++ API: encoded into memory, then one atomic write.
#include "image/exr.hpp"

#include "image/atomic_file.hpp"

#include <phong/error.hpp>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>


namespace phong {

namespace {

constexpr const char* kChannels[4] = {"R", "G", "B", "A"};

// Slices of an interleaved RGBA float buffer whose first row is (0, 0).
Imf::FrameBuffer slices(float* base, int width) {
    Imf::FrameBuffer fb;
    const std::size_t pixel = 4 * sizeof(float), row = pixel * std::size_t(width);
    for (int c = 0; c < 4; ++c) fb.insert(kChannels[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(base + c), pixel, row));
    return fb;
}

} // namespace

void writeExr(const std::string& path, int width, int height, const std::vector<float>& rgba) {
    std::string bytes;
    try {
        Imf::Header header(width, height);
        for (const char* c : kChannels) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
        Imf::StdOSStream out;
        {
            Imf::OutputFile file(out, header); // its destructor writes the line offset table
            // OpenEXR reads through the slices only; the cast drops const for its interface.
            file.setFrameBuffer(slices(const_cast<float*>(rgba.data()), width));
            file.writePixels(height);
        }
        bytes = out.str();
    } catch (const std::exception& e) {
        throw backendError("cannot write EXR '" + path + "': " + e.what());
    }
    writeFileAtomically(path, {reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, "EXR");
}

std::vector<float> readExr(const std::string& path, int& width, int& height) {
    try {
        Imf::InputFile file(path.c_str());
        Imath::Box2i window = file.header().dataWindow();
        width = window.max.x - window.min.x + 1;
        height = window.max.y - window.min.y + 1;
        std::vector<float> rgba(std::size_t(width) * std::size_t(height) * 4, 0.0f);
        float* origin = rgba.data() - (std::ptrdiff_t(window.min.y) * width + window.min.x) * 4;
        file.setFrameBuffer(slices(origin, width));
        file.readPixels(window.min.y, window.max.y);
        return rgba;
    } catch (const std::exception& e) {
        throw inputError(path, 0, std::string("invalid EXR: ") + e.what());
    }
}

} // namespace phong
