// Dear ImGui's draw lists on OpenGL ES 3.0: consumes ImDrawData (triangles in window
// coordinates, a font atlas); produces them blended over the default framebuffer. Debian's
// libimgui ships its OpenGL 3 renderer built for desktop GL's loader, which a GLES context
// does not offer, so the viewer draws ImGui's lists itself with src/gl's program helper.
#pragma once

#include "gl/program.hpp"

struct ImDrawData;

namespace phong::viewer {

class ImGuiGles3 {
  public:
    ImGuiGles3(); // needs a current context and ImGui::CreateContext() done
    ~ImGuiGles3();
    ImGuiGles3(const ImGuiGles3&) = delete;
    ImGuiGles3& operator=(const ImGuiGles3&) = delete;

    void render(const ImDrawData* data);

  private:
    gl::Program program_;
    GLint projection_ = -1;
    GLuint font_ = 0, vao_ = 0, vertices_ = 0, indices_ = 0;
};

} // namespace phong::viewer
