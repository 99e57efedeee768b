#include "app/gui.h"

#include <iostream>
#include <memory>

#include "app/window_glfw.h"

namespace snakesim::app {

namespace {
int NoDisplay(const std::string& why, const std::string& scenario) {
  std::cout << "snakesim: no display (" << why << ")";
  if (scenario != "default") {
    std::cout << "; run it headless with: snakesim run " << scenario << "\n";
    return 1;
  }
  std::cout << "; running the default scenario headless instead\n";
  return RunDefault();
}
}  // namespace

Action AddGuiCommand(CLI::App& app) {
  auto opt = std::make_shared<GuiOptions>();
  CLI::App* c =
      app.add_subcommand("gui", "Open the interactive simulator (the default without a subcommand)");
  c->add_option("scenario", opt->scenario, "Scenario file or registered name")->capture_default_str();
  c->add_option("--dump-state", opt->dump_state,
                "Write the session state to FILE every 0.1 s and at exit (JSON if FILE ends in .json, else "
                "key-value lines)");
  c->add_option("--quit-after", opt->quit_after, "Quit after this many wall-clock seconds")
      ->check(FiniteNumber() & CLI::Range(0., 1e7));
  c->add_option("--width", opt->width, "Window width (default: the saved size, or 1280)")
      ->check(CLI::Range(0, 16384));
  c->add_option("--height", opt->height, "Window height (default: the saved size, or 800)")
      ->check(CLI::Range(0, 16384));
  c->add_flag("--paused", opt->paused, "Start paused");
  c->add_option("--record-cap", opt->record_cap_mb,
                "The session record's cap on disk [MB] ($XDG_CACHE_HOME/snakesim; oldest rows dropped)")
      ->check(FiniteNumber() & CLI::Range(1., 1e7))
      ->capture_default_str();
  c->add_option("--keyframe-period", opt->keyframe_period,
                "Simulated seconds between keyframes, from which resume starts (0: none, resume from t = 0)")
      ->check(FiniteNumber() & CLI::Range(0., 1e6))
      ->capture_default_str();
  return [c, opt]() -> int {
    if (!c->parsed()) return -1;
    std::string why;
    const int rc = RunWindow(*opt, &why);
    return rc == kNoDisplay ? NoDisplay(why, opt->scenario) : rc;
  };
}

void AddWindowSizeOptions(CLI::App& app, GuiOptions* opt) {
  app.add_option("--width", opt->width, "Window width (as gui --width)")->check(CLI::Range(0, 16384));
  app.add_option("--height", opt->height, "Window height (as gui --height)")->check(CLI::Range(0, 16384));
}

int RunGuiOrHeadless(const GuiOptions& opt) {
  std::string why;
  const int rc = RunWindow(opt, &why);
  return rc == kNoDisplay ? NoDisplay(why, "default") : rc;
}

}  // namespace snakesim::app
