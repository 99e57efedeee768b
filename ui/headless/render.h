#pragma once
// `snakesim render`: run a session to time T headless, then render the UI into an image through the same
// frame function as the window. Also used by the screenshot tests.
#include <string>
#include <vector>

#include "session/session.h"
#include "ui/headless/image.h"
#include "ui/ui_state.h"

namespace snakesim::ui {

struct RenderOptions {
  double at = 0.;  // simulate to this time first [s]
  int width = 1280, height = 800;
  float scale = 1.f;  // UI scale (HiDPI)
  bool toolbar = true, controls = true, plots = true, help = false;
  std::vector<std::string>
      open;               // control sections to open (steering, joints, gains, scenario, view, export)
  std::string plot_tab;   // tracking, errors or cost
  std::vector<int> fail;  // joints (0-based) to fail at t = 0
  int frames = 3;         // frames rendered (≥ 2: the first lacks the windows' resize grips)
};

// Panel names accepted by --panels: toolbar, controls, plots, help, all, none. "" or an error.
std::string ParsePanels(const std::string& list, RenderOptions* o);

// Steps the session to o.at, then renders. The run-state readouts are fixed (60 FPS, 1× real time) so
// that the same scenario gives the same pixels on every machine with the same Mesa.
Image RenderSession(Session& s, UiState& ui, const RenderOptions& o, std::string* error);

}  // namespace snakesim::ui
