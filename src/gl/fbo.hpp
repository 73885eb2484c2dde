// The frame's render target: consumes a size and a colour format; produces a framebuffer
// object with an RGBA8 (or, for the per-term images, RGBA32F) colour renderbuffer and a
// DEPTH_COMPONENT24 depth renderbuffer, and reads it back into a phong::Image (FloatImage),
// top row first. With 4 samples (RenderOptions::msaa) both renderbuffers are multisampled and
// readBack first resolves the colour into a single-sample renderbuffer with glBlitFramebuffer.
#pragma once

#include <phong/image.hpp>

#include <GLES3/gl3.h>

namespace phong::gl {

// Owns the FBO and its renderbuffers; kept across frames and rebuilt when the size changes.
class Framebuffer {
  public:
    Framebuffer() = default;
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    // Binds a width×height target, (re)creating it if the size changed. Throws backendError
    // if the size is below 1 or above GL_MAX_RENDERBUFFER_SIZE, or the FBO is incomplete.
    // GL_RGBA32F needs EXT_color_buffer_float (the caller checks).
    void bind(int width, int height, GLenum colourFormat = GL_RGBA8, int samples = 1);

    // glReadPixels(RGBA, UNSIGNED_BYTE) with pack alignment 1, rows flipped so that row 0 is
    // the top (GL's row 0 is the bottom).
    void readBack(Image& image) const; // resized to the framebuffer, top row first
    // The same with glReadPixels(RGBA, FLOAT), for a GL_RGBA32F target.
    FloatImage readBackFloat() const;

  private:
    void release();
    void createResolveTarget();
    void checkComplete(const char* what);

    GLuint fbo_ = 0;
    GLuint colour_ = 0;
    GLuint depth_ = 0;
    GLuint resolveFbo_ = 0; // samples_ > 1: the single-sample target of the resolve blit
    GLuint resolveColour_ = 0;
    int samples_ = 1;
    GLenum format_ = GL_RGBA8;
    int width_ = 0;
    int height_ = 0;
};

} // namespace phong::gl
