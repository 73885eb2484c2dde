// One frame of the viewer into the window's default framebuffer: consumes the ViewerState;
// produces the picture with the chosen back end — gl drawing straight into the window, or
// soft rendering a phong::Image that is then copied into the window — so the two can be
// compared live. Also reads the window back as an Image for screenshots.
#pragma once

#include "gl/fbo.hpp"
#include "gl/gl_renderer.hpp"
#include "viewer/viewer_state.hpp"

#include <functional>
#include <memory>

namespace phong::viewer {

class FramePainter {
  public:
    // `makeSoft` builds the soft back end on first use (null where there is none: the web).
    explicit FramePainter(std::function<std::unique_ptr<Renderer>()> makeSoft);
    ~FramePainter();
    FramePainter(const FramePainter&) = delete;
    FramePainter& operator=(const FramePainter&) = delete;

    // Draws state.scene at width × height pixels (the framebuffer's size, not the window's).
    // Throws phong::Error from the back end.
    void paint(ViewerState& state, int width, int height);

    // The default framebuffer's pixels as drawn so far this frame, top row first.
    Image readWindow(int width, int height);

    std::string description(Backend backend) const;

  private:
    void showImage(const Image& image);

    gl::GlRenderer gl_{gl::GlRenderer::InCurrentContext{}};
    std::function<std::unique_ptr<Renderer>()> makeSoft_;
    std::unique_ptr<Renderer> soft_;
    Image softFrame_; // reused from frame to frame
    gl::Framebuffer capture_; // the window copied here, to read it back the way gl renders do
    unsigned texture_ = 0, readFbo_ = 0; // the soft back end's image, and a framebuffer to blit it from
    int textureWidth_ = 0, textureHeight_ = 0;
};

} // namespace phong::viewer
