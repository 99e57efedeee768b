#include "ui/headless/render.h"

#include <sstream>

#include "session/requests.h"
#include "ui/headless/renderer.h"

namespace snakesim::ui {

std::string ParsePanels(const std::string& list, RenderOptions* o) {
  o->toolbar = o->controls = o->plots = o->help = false;
  std::stringstream in(list);
  std::string p;
  while (std::getline(in, p, ',')) {
    if (p == "all")
      o->toolbar = o->controls = o->plots = true;
    else if (p == "none")
      continue;
    else if (p == "toolbar")
      o->toolbar = true;
    else if (p == "controls")
      o->controls = true;
    else if (p == "plots")
      o->plots = true;
    else if (p == "help")
      o->help = true;
    else
      return "unknown panel '" + p + "' (toolbar, controls, plots, help, all, none)";
  }
  return "";
}

Image RenderSession(Session& s, UiState& ui, const RenderOptions& o, std::string* error) {
  RequestQueue q;
  for (int j : o.fail) q.post(SetJointFailed{j, true});
  ApplyRequests(s, q);
  // Whole control steps up to the first at or after o.at (advance() would sum the steps' durations, and the
  // rounding of that sum can take one step more).
  while (s.sim().time() < o.at - 1e-9 && s.step()) {
  }
  HeadlessRenderer r(o.width, o.height, o.scale);
  if (!r.ok()) {
    if (error) *error = r.error();
    return {};
  }
  ui.show_toolbar = o.toolbar;
  ui.show_controls = o.controls;
  ui.show_plots = o.plots;
  ui.show_help = o.help;
  ui.open_sections = o.open;
  ui.select_plot_tab = o.plot_tab;
  ui.fit_requested = true;
  for (int k = 0; k < std::max(2, o.frames); ++k) {
    ui.run.playing = !s.sim().diverged();
    ui.rendered = true;  // the toolbar says "render", not a frame rate
    ui.run.rtf = ui.run.playing ? ui.run.speed : 0.;
    ui.run.lagging = 0.;
    if (k == 1) {  // the panels have their sizes now: fit the robot into what they leave free
      ui.fit_requested = true;
      ui.open_sections = o.open;
    }
    r.frame(ui, s, q, FrameInput{1. / 60., {}});
    q.items.clear();  // nothing to apply: no input
  }
  Image im;
  im.width = o.width;
  im.height = o.height;
  im.rgba = r.pixels();
  return im;
}

}  // namespace snakesim::ui
