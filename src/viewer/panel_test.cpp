// The ImGui panel laid out without a window or GL (ImGui builds draw lists on the CPU): every
// label must fit inside the panel, as a user sees it — a label cut off at the panel's edge
// ("md factor (diffus") makes the content wider than the window's content region.
#include "viewer/controls.hpp"
#include "viewer/panel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <imgui.h>
#include <imgui_internal.h>

namespace phong::viewer {
namespace {

// Lays the panel out `frames` times (ImGui sizes a window from the frame before).
ImGuiWindow* layOut(ViewerState& state, int frames) {
    for (int i = 0; i < frames; ++i) {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(float(state.options.width), float(state.options.height));
        io.DeltaTime = 1.0f / 60.0f;
        ImGui::NewFrame();
        drawPanel(state, "gl: llvmpipe (LLVM 15.0.6, 256 bits)");
        ImGui::Render();
    }
    return ImGui::FindWindowByName(kPanelTitle);
}

TEST(Panel, EveryLabelFitsInThePanel) {
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    ImGui::GetIO().Fonts->GetTexDataAsAlpha8(&pixels, &w, &h); // builds the font atlas
    ViewerState state = chapterState(1280, 720);
    addLight(state);                                                        // a point light: position, attenuation
    setControl(state, "light1.type", std::array<float, 1>{2.0f}.data(), 1); // a spot: the cone's labels too
    ImGuiWindow* window = layOut(state, 3);
    ASSERT_NE(window, nullptr);
    EXPECT_LE(window->ContentSize.x, window->ContentRegionRect.GetWidth() + 0.5f)
        << "content " << window->ContentSize.x << " px wide in a " << window->ContentRegionRect.GetWidth()
        << " px content region: a label is cut off";
    float longest = 0.0f;
    for (const Control& c : controls(state)) longest = std::max(longest, ImGui::CalcTextSize(c.label.c_str()).x);
    EXPECT_GT(longest, 100.0f) << "the labels were measured with a real font";
    ImGui::DestroyContext();
}

} // namespace
} // namespace phong::viewer
