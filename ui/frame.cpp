#include "ui/frame.h"

#include <imgui.h>

#include "ui/panels.h"
#include "ui/viewport.h"

namespace snakesim::ui {

void DrawFrame(UiState& ui, const Session& s, RequestQueue& q, const FrameInput& in) {
  ui.widgets.clear();  // the panels name the buttons they draw this frame
  HandleKeys(ui, s, q, in.gamepad, in.dt);
  DrawViewport(ui, s, q);
  DrawToolbar(ui, s, q);
  DrawControls(ui, s, q);
  DrawPlots(ui, s);
  DrawHelp(ui);
  DrawStatus(ui, s);
}

}  // namespace snakesim::ui
