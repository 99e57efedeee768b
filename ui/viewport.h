#pragma once
// The viewport: the world drawn behind the panels (grid, scale bar, snake, references, trail, ghost,
// friction arrows) and its mouse input (pan, zoom, click a joint, drag a target).
#include <imgui.h>

#include "session/requests.h"
#include "session/session.h"
#include "ui/ui_state.h"

namespace snakesim::ui {

// A full-display window at the back: draws the scene and handles the mouse where no panel is.
void DrawViewport(UiState& ui, const Session& session, RequestQueue& queue);
// The scene alone, into any draw list, with ui.view as the camera. The viewport leaves the ground to the
// frame's clear colour (a full-screen quad costs llvmpipe several ms); figures fill it.
void DrawScene(ImDrawList* dl, const UiState& ui, const Session& session, bool fill_background);

// The ground's colour: the clear colour of the window and the headless frame.
constexpr ImU32 kGroundColor = IM_COL32(28, 31, 36, 255);

}  // namespace snakesim::ui
