// `snakesim render SCENARIO [--at T] [--size WxH] [--panels LIST] [--open LIST] [--tab TAB] --out PNG`
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/gui.h"
#include "app/progress.h"
#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "io/scenario_file.h"
#include "session/registry.h"
#include "session/requests.h"
#include "ui/headless/render.h"

namespace snakesim::app {

namespace {
struct RenderArgs {
  std::string scenario = "default", out, size = "1280x800", panels = "all", tab;
  std::vector<std::string> open;
  std::vector<int> fail;
  double at = 0., scale = 1.;
};

int DoRender(const RenderArgs& a) {
  ui::RenderOptions o;
  o.at = a.at;
  o.scale = static_cast<float>(a.scale);
  if (std::sscanf(a.size.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 64 || o.height < 64 ||
      o.width > 8192 || o.height > 8192)
    throw InputError("--size " + a.size + ": expected WxH, e.g. 1280x800 (64 … 8192)");
  if (const std::string e = ui::ParsePanels(a.panels, &o); !e.empty()) throw InputError("--panels: " + e);
  o.open = a.open;
  o.plot_tab = a.tab;
  const Scenario s = LoadScenario(ResolveScenarioPath(a.scenario));
  for (int j : a.fail) {
    if (j < 1 || j > s.robot.n - 1)
      throw InputError(fmt::format("--fail {}: joints are 1 … {}", j, s.robot.n - 1));
    o.fail.push_back(j - 1);
  }
  // The PNG's directory before the simulation (which `--at` can make long).
  const std::string dir = std::filesystem::path(a.out).parent_path().string();
  if (a.out.empty()) throw InputError("--out '': empty file name");
  PrepareOutputDir(dir.empty() ? "." : dir, "--out");
  Session session(s, RegisteredReferences());
  {
    // The failures first, then whole control steps up to --at (what ui::RenderSession does, which then has
    // nothing left to step), with progress on a terminal.
    RequestQueue q;
    for (int j : o.fail) q.post(SetJointFailed{j, true});
    ApplyRequests(session, q);
    o.fail.clear();
    Progress progress("render " + s.name, 1.);
    while (session.sim().time() < o.at - 1e-9 && session.step())
      if (progress.enabled() && session.sim().steps() % 256 == 0) progress.time(session.sim().time(), o.at);
  }
  ui::UiState ui;
  ui.scenario_names = ListScenarios();
  std::string err;
  const ui::Image im = ui::RenderSession(session, ui, o, &err);
  if (im.empty()) {
    std::cerr << "snakesim: render: " << err << "\n";
    return 1;
  }
  if (const std::string e = ui::SavePng(a.out, im); !e.empty()) throw InputError(e);
  std::cout << fmt::format("wrote {} ({}x{}, {} at t = {:.3f} s{})\n", a.out, im.width, im.height, s.name,
                           session.sim().time(), session.sim().diverged() ? ", diverged" : "");
  return 0;
}
}  // namespace

Action AddRenderCommand(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* c =
      app.add_subcommand("render", "Run a scenario to a time headless and write the UI as a PNG (OSMesa)");
  c->add_option("scenario", a->scenario, "Scenario file or registered name")->capture_default_str();
  c->add_option("--at", a->at, "Simulate to this time first [s]")
      ->check(CLI::Range(0., 1e6))
      ->capture_default_str();
  c->add_option("--size", a->size, "Image size WxH")->capture_default_str();
  c->add_option("--scale", a->scale, "UI scale (HiDPI)")->check(CLI::Range(0.5, 4.))->capture_default_str();
  c->add_option("--panels", a->panels, "Panels shown: toolbar,controls,plots,help, all or none")
      ->capture_default_str();
  c->add_option("--open", a->open, "Control sections open: steering joints gains scenario view export")
      ->delimiter(',')
      ->check(CLI::IsMember({"steering", "joints", "gains", "scenario", "view", "export"}));
  c->add_option("--tab", a->tab, "Plots tab")->check(CLI::IsMember({"tracking", "errors", "cost"}));
  c->add_option("--fail", a->fail, "Joints (1-based) failed from t = 0")->delimiter(',');
  c->add_option("--out", a->out, "PNG file to write")->required();
  return [c, a]() -> int {
    if (!c->parsed()) return -1;
    return DoRender(*a);
  };
}

}  // namespace snakesim::app
