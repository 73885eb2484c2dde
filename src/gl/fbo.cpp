// Framebuffer object and readback (see fbo.hpp).
#include "gl/fbo.hpp"

#include "gl/gl_error.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <string>

namespace phong::gl {

namespace {

void checkSize(int width, int height) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (width < 1 || height < 1 || width > maxSize || height > maxSize)
        throw backendError("gl: image size " + std::to_string(width) + "x" + std::to_string(height) +
                           " is outside 1.." + std::to_string(maxSize) + " (GL_MAX_RENDERBUFFER_SIZE)");
}

std::string framebufferStatusName(GLenum status) {
    switch (status) {
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
        return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
        return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS:
        return "GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS";
    case GL_FRAMEBUFFER_UNSUPPORTED:
        return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE:
        return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    default:
        return "status " + std::to_string(status);
    }
}

GLuint renderbuffer(GLenum format, int width, int height, int samples = 1) {
    GLuint name = 0;
    glGenRenderbuffers(1, &name);
    glBindRenderbuffer(GL_RENDERBUFFER, name);
    if (samples > 1)
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
    else
        glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    return name;
}

void checkSamples(int samples) {
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (samples > maxSamples)
        throw backendError("gl: --msaa " + std::to_string(samples) + " needs " + std::to_string(samples) +
                           " samples; GL_MAX_SAMPLES is " + std::to_string(maxSamples));
}

} // namespace

Framebuffer::~Framebuffer() { release(); }

void Framebuffer::release() {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (colour_) glDeleteRenderbuffers(1, &colour_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    if (resolveFbo_) glDeleteFramebuffers(1, &resolveFbo_);
    if (resolveColour_) glDeleteRenderbuffers(1, &resolveColour_);
    fbo_ = colour_ = depth_ = resolveFbo_ = resolveColour_ = 0;
    width_ = height_ = 0;
}

void Framebuffer::bind(int width, int height, GLenum colourFormat, int samples) {
    checkSize(width, height);
    if (fbo_ && width == width_ && height == height_ && colourFormat == format_ && samples == samples_) {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        return;
    }
    release();
    if (samples > 1) checkSamples(samples);
    colour_ = renderbuffer(colourFormat, width, height, samples);
    format_ = colourFormat;
    samples_ = samples;
    depth_ = renderbuffer(GL_DEPTH_COMPONENT24, width, height, samples);
    width_ = width;
    height_ = height;
    if (samples > 1) createResolveTarget();
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    checkGl("creating the " + std::to_string(width) + "x" + std::to_string(height) + " framebuffer");
    checkComplete(samples > 1 ? " x4 samples" : "");
}

void Framebuffer::createResolveTarget() {
    resolveColour_ = renderbuffer(format_, width_, height_);
    glGenFramebuffers(1, &resolveFbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveColour_);
    checkComplete(" (resolve target)");
}

void Framebuffer::checkComplete(const char* what) {
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status == GL_FRAMEBUFFER_COMPLETE) return;
    GLenum format = format_;
    release();
    std::string colour = format == GL_RGBA32F ? "RGBA32F" : "RGBA8";
    throw backendError("gl: framebuffer (" + colour + " + DEPTH_COMPONENT24" + what +
                       ") is incomplete: " + framebufferStatusName(status));
}

void Framebuffer::readBack(Image& image) const {
    image.resize(width_, height_);
    if (samples_ > 1) { // the resolve: llvmpipe averages the samples (u_blitter's msaa_resolve shader)
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo_);
        checkGl("resolving the multisampled framebuffer");
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    if (samples_ > 1) glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    checkGl("glReadPixels");
    // GL's row 0 is the bottom of the picture; Image's is the top.
    std::size_t rowBytes = std::size_t(width_) * 4;
    for (int y = 0; y < height_ / 2; ++y)
        std::swap_ranges(image.at(0, y), image.at(0, y) + rowBytes, image.at(0, height_ - 1 - y));
}

FloatImage Framebuffer::readBackFloat() const {
    FloatImage image{width_, height_, std::vector<float>(std::size_t(width_) * std::size_t(height_) * 4)};
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, image.rgba.data());
    checkGl("glReadPixels (float)");
    std::size_t rowFloats = std::size_t(width_) * 4;
    for (int y = 0; y < height_ / 2; ++y)
        std::swap_ranges(image.rgba.begin() + std::ptrdiff_t(std::size_t(y) * rowFloats),
                         image.rgba.begin() + std::ptrdiff_t(std::size_t(y + 1) * rowFloats),
                         image.rgba.begin() + std::ptrdiff_t(std::size_t(height_ - 1 - y) * rowFloats));
    return image;
}

} // namespace phong::gl
