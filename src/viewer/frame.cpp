// The viewer's frame (see frame.hpp). The soft image and the screenshot go through
// glBlitFramebuffer, which WebGL 2 has too, so neither needs a shader of its own.
#include "viewer/frame.hpp"

#include "gl/gl_error.hpp"

#include <phong/error.hpp>

#include <GLES3/gl3.h>

namespace phong::viewer {

FramePainter::FramePainter(std::function<std::unique_ptr<Renderer>()> makeSoft) : makeSoft_(std::move(makeSoft)) {}

FramePainter::~FramePainter() {
    glDeleteFramebuffers(1, &readFbo_);
    glDeleteTextures(1, &texture_);
}

std::string FramePainter::description(Backend backend) const {
    if (backend == Backend::Soft) return soft_ ? soft_->description() : "soft: not started";
    return gl_.description();
}

void FramePainter::paint(ViewerState& state, int width, int height) {
    state.options.width = width;
    state.options.height = height;
    if (state.backend == Backend::Soft && !soft_ && makeSoft_) soft_ = makeSoft_();
    if (state.backend == Backend::Soft && soft_) {
        soft_->render(state.scene, state.options, softFrame_);
        showImage(softFrame_);
        return;
    }
    state.backend = Backend::Gl;
    if (state.options.msaa > 1) { // the window has one sample: render, resolve and show the image
        gl_.render(state.scene, state.options, softFrame_);
        showImage(softFrame_);
        return;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.drawFrame(state.scene, state.options);
}

void FramePainter::showImage(const Image& image) {
    if (!texture_) {
        glGenTextures(1, &texture_);
        glGenFramebuffers(1, &readFbo_);
    }
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (image.width != textureWidth_ || image.height != textureHeight_) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        textureWidth_ = image.width;
        textureHeight_ = image.height;
    }
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, readFbo_);
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glDisable(GL_SCISSOR_TEST);
    // The image's row 0 is its top and sits in the texture's row 0; GL's row 0 is the bottom,
    // so the destination rectangle is given upside down.
    glBlitFramebuffer(0, 0, image.width, image.height, 0, image.height, image.width, 0, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl::checkGl("showing the soft back end's image");
}

Image FramePainter::readWindow(int width, int height) {
    capture_.bind(width, height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glDisable(GL_SCISSOR_TEST);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    capture_.bind(width, height); // as read framebuffer too, for readBack
    Image image;
    capture_.readBack(image);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return image;
}

} // namespace phong::viewer
