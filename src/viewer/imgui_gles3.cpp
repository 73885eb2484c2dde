// ImGui's renderer for OpenGL ES 3.0 (see imgui_gles3.hpp). The state it changes (blend,
// scissor, depth) is set again by the next frame's back end, which sets all it relies on.
#include "viewer/imgui_gles3.hpp"

#include "gl/gl_error.hpp"

#include <imgui.h>

#include <cstddef>
#include <cstdint>

namespace phong::viewer {
namespace {

constexpr const char* kVertex = R"(#version 300 es
uniform mat4 projection;
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 colour;
out vec2 f_uv;
out vec4 f_colour;
void main() {
    f_uv = uv;
    f_colour = colour;
    gl_Position = projection * vec4(position, 0.0, 1.0);
})";

constexpr const char* kFragment = R"(#version 300 es
precision mediump float;
uniform sampler2D atlas;
in vec2 f_uv;
in vec4 f_colour;
out vec4 fragColor;
void main() { fragColor = f_colour * texture(atlas, f_uv); })";

} // namespace

ImGuiGles3::ImGuiGles3() : program_(gl::compileProgram(kVertex, kFragment, "ImGui panel")) {
    projection_ = program_.uniform("projection");
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    glGenTextures(1, &font_);
    glBindTexture(GL_TEXTURE_2D, font_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(std::uintptr_t(font_)));

    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vertices_);
    glGenBuffers(1, &indices_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vertices_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
    auto attribute = [](GLuint index, GLint size, GLenum type, GLboolean norm, std::size_t offset) {
        glEnableVertexAttribArray(index);
        glVertexAttribPointer(index, size, type, norm, sizeof(ImDrawVert), reinterpret_cast<void*>(offset));
    };
    attribute(0, 2, GL_FLOAT, GL_FALSE, offsetof(ImDrawVert, pos));
    attribute(1, 2, GL_FLOAT, GL_FALSE, offsetof(ImDrawVert, uv));
    attribute(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(ImDrawVert, col));
    glBindVertexArray(0);
    gl::checkGl("creating the ImGui renderer");
}

ImGuiGles3::~ImGuiGles3() {
    glDeleteBuffers(1, &vertices_);
    glDeleteBuffers(1, &indices_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteTextures(1, &font_);
}

void ImGuiGles3::render(const ImDrawData* data) {
    ImVec2 scale = data->FramebufferScale;
    int fbWidth = int(data->DisplaySize.x * scale.x), fbHeight = int(data->DisplaySize.y * scale.y);
    if (fbWidth <= 0 || fbHeight <= 0) return;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fbWidth, fbHeight);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_SCISSOR_TEST);
    glUseProgram(program_.name());
    // Window coordinates (y down, origin DisplayPos) → clip space.
    float l = data->DisplayPos.x, r = l + data->DisplaySize.x, t = data->DisplayPos.y, b = t + data->DisplaySize.y;
    const float ortho[16] = {2 / (r - l), 0, 0, 0, 0, 2 / (t - b), 0, 0, 0, 0, -1, 0,
                             (r + l) / (l - r), (t + b) / (b - t), 0, 1};
    glUniformMatrix4fv(projection_, 1, GL_FALSE, ortho);
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(vao_); // binds indices_ too; the vertex buffer binding is not VAO state
    glBindBuffer(GL_ARRAY_BUFFER, vertices_);
    for (int n = 0; n < data->CmdListsCount; ++n) {
        const ImDrawList* list = data->CmdLists[n];
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(list->VtxBuffer.Size * sizeof(ImDrawVert)), list->VtxBuffer.Data,
                     GL_STREAM_DRAW);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(list->IdxBuffer.Size * sizeof(ImDrawIdx)),
                     list->IdxBuffer.Data, GL_STREAM_DRAW);
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            float x0 = (cmd.ClipRect.x - l) * scale.x, y0 = (cmd.ClipRect.y - t) * scale.y;
            float x1 = (cmd.ClipRect.z - l) * scale.x, y1 = (cmd.ClipRect.w - t) * scale.y;
            if (x1 <= x0 || y1 <= y0) continue;
            glScissor(int(x0), int(float(fbHeight) - y1), int(x1 - x0), int(y1 - y0)); // GL's y is up
            glBindTexture(GL_TEXTURE_2D, GLuint(reinterpret_cast<std::uintptr_t>(cmd.GetTexID())));
            GLenum type = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
            glDrawElements(GL_TRIANGLES, GLsizei(cmd.ElemCount), type,
                           reinterpret_cast<void*>(cmd.IdxOffset * sizeof(ImDrawIdx)));
        }
    }
    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    gl::checkGl("drawing the ImGui panel");
}

} // namespace phong::viewer
