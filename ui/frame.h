#pragma once
// The one frame function: the whole UI for a frame, drawn between ImGui::NewFrame() and ImGui::Render().
// The window (app/window_glfw.cpp) and the headless OSMesa renderer both call it, so they draw the same.
#include "session/requests.h"
#include "session/session.h"
#include "session/steering.h"
#include "ui/ui_state.h"

namespace snakesim::ui {

struct FrameInput {
  double dt = 1. / 60.;  // wall time since the last frame [s]
  GamepadInput gamepad;
};

void DrawFrame(UiState& ui, const Session& session, RequestQueue& queue, const FrameInput& in);

}  // namespace snakesim::ui
