// The ImGui panel (see panel.hpp).
#include "viewer/panel.hpp"

#include "viewer/controls.hpp"

#include <algorithm>
#include <cfloat>
#include <imgui.h>

namespace phong::viewer {
namespace {

// One widget; the value is edited in a copy and applied through setControl, which keeps
// the model's preconditions.
void widget(ViewerState& state, const Control& c) {
    const char* label = c.label.c_str();
    ImGui::PushID(c.id.c_str());
    if (c.kind == ControlKind::Choice) {
        int index = c.choice;
        std::string items;
        for (const std::string& s : c.choices) items += s + '\0';
        if (ImGui::Combo(label, &index, items.c_str())) {
            float v = float(index);
            setControl(state, c.id, &v, 1);
        }
    } else if (c.kind == ControlKind::Colour) {
        float v[3] = {c.value[0], c.value[1], c.value[2]};
        if (ImGui::ColorEdit3(label, v, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR)) setControl(state, c.id, v, 3);
    } else if (c.kind == ControlKind::Vector) {
        float v[3] = {c.value[0], c.value[1], c.value[2]};
        if (ImGui::SliderFloat3(label, v, c.min, c.max)) setControl(state, c.id, v, 3);
    } else {
        float v = c.value[0];
        ImGuiSliderFlags flags = c.id == "sh" ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None;
        if (ImGui::SliderFloat(label, &v, c.min, c.max, "%.3f", flags)) setControl(state, c.id, &v, 1);
    }
    ImGui::PopID();
}

// Widgets take a fixed width and their labels the rest: the window is never narrower than
// the longest label needs ("direction to the light"), so none is cut off.
float itemWidth() { return ImGui::GetFontSize() * 13.0f; }

float minimumWidth(const std::vector<Control>& list) {
    const ImGuiStyle& style = ImGui::GetStyle();
    float label = 0.0f;
    for (const Control& c : list) label = std::max(label, ImGui::CalcTextSize(c.label.c_str()).x);
    return itemWidth() + style.ItemInnerSpacing.x + label + 2.0f * style.WindowPadding.x + style.ScrollbarSize;
}

} // namespace

const char* const kPanelTitle = "phong: Phong lighting (chapter IX)";

void drawPanel(ViewerState& state, const std::string& backendLine) {
    std::vector<Control> list = controls(state);
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(minimumWidth(list), 0), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(minimumWidth(list), 0), ImVec2(FLT_MAX, FLT_MAX));
    ImGui::SetNextWindowCollapsed(state.options.width < 640, ImGuiCond_FirstUseEver);
    ImGui::Begin(kPanelTitle);
    ImGui::PushItemWidth(itemWidth());
    ImGui::Text("%s", backendLine.c_str());
    ImGui::Text("frame %.2f ms  (%.0f fps)", double(state.frameMs), state.frameMs > 0 ? 1000.0 / double(state.frameMs) : 0.0);
    ImGui::Checkbox("spin 60 deg/s (space)", &state.spin);
    bool msaa = state.options.msaa > 1; // issue 17: image quality
    if (ImGui::Checkbox("4x MSAA", &msaa)) state.options.msaa = msaa ? 4 : 1;
    ImGui::SameLine();
    ImGui::Checkbox("shadows", &state.options.shadows);
    if (ImGui::Button("screenshot (P)")) state.screenshotRequested = true;
    if (!state.status.empty()) ImGui::TextWrapped("%s", state.status.c_str());
    // The list is rebuilt every frame: a choice (a light's type) may change what follows it.
    std::string open;
    bool shown = true;
    for (const Control& c : list) {
        if (c.group != open) {
            open = c.group;
            shown = ImGui::CollapsingHeader(c.group.c_str(), ImGuiTreeNodeFlags_DefaultOpen);
        }
        if (shown) widget(state, c);
    }
    if (ImGui::Button("add point light")) addLight(state);
    ImGui::SameLine();
    if (ImGui::Button("remove last light")) removeLight(state);
    ImGui::PopItemWidth();
    ImGui::End();
}

} // namespace phong::viewer
