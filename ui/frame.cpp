#include "ui/frame.h"

#include <imgui.h>

#include <algorithm>

#include "ui/panels.h"
#include "ui/viewport.h"

namespace snakesim::ui {

void DrawFrame(UiState& ui, const Session& s, RequestQueue& q, const FrameInput& in) {
  ui.widgets.clear();  // the panels name the buttons they draw this frame
  HandleKeys(ui, s, q, in.gamepad, in.dt);
  ui.shown_history.update(ui.timeline, s, std::max(ui.plot_window, ui.view_options.trail_seconds),
                          ui.view_options.ahead_seconds);
  if (ui.layout.reset_requested) ui.show_controls = ui.show_plots = ui.show_toolbar = true;
  DrawViewport(ui, s, q);
  DrawToolbar(ui, s, q);
  DrawControls(ui, s, q);
  DrawPlots(ui, s);
  DrawHelp(ui);
  DrawQuitDialog(ui, s);
  DrawStatus(ui, s);
  DrawResumeProgress(ui, s, q);
  if (ui.layout.reset_requested) {
    ui.layout.reset_requested = false;
    ui.log("layout reset");
  }
}

}  // namespace snakesim::ui
