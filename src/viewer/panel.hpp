// The desktop viewer's Dear ImGui panel: consumes the ViewerState and controls.hpp's list;
// produces widgets — a colour picker per colour, sliders for vectors and scalars, combos
// for choices — grouped as the list groups them, plus the frame time, lights to add or
// remove, and the screenshot button. Edits go through setControl, as the web page's do.
#pragma once

#include "viewer/viewer_state.hpp"

#include <string>

namespace phong::viewer {

// The panel window's title (tests find the window by it).
extern const char* const kPanelTitle;

// Call between ImGui::NewFrame() and ImGui::Render(). `backendLine` describes the back end.
void drawPanel(ViewerState& state, const std::string& backendLine);

} // namespace phong::viewer
