// snakesim: the command-line entry point. With no subcommand it opens the interactive window (or, with no
// display, runs the default scenario headless).
#include <CLI/CLI.hpp>
#include <iostream>
#include <vector>

#include "app/commands.h"
#include "app/gui.h"
#include "io/json_reader.h"

int main(int argc, char** argv) {
  CLI::App app{"snakesim: head-trajectory tracking control of a planar snake robot"};
  app.require_subcommand(0, 1);
  snakesim::app::GuiOptions window;
  snakesim::app::AddWindowSizeOptions(app, &window);
  std::vector<snakesim::app::Action> actions;
  actions.push_back(snakesim::app::AddRunCommand(app));
  actions.push_back(snakesim::app::AddSweepCommand(app));
  actions.push_back(snakesim::app::AddTableCommand(app));
  actions.push_back(snakesim::app::AddBenchCommand(app));
  actions.push_back(snakesim::app::AddSoakCommand(app));
  actions.push_back(snakesim::app::AddGuiCommand(app));
  actions.push_back(snakesim::app::AddRenderCommand(app));
  actions.push_back(snakesim::app::AddScriptCommand(app));
  actions.push_back(snakesim::app::AddPlotCommand(app));
  actions.push_back(snakesim::app::AddReproduceCommand(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (const auto& a : actions) {
      const int rc = a();
      if (rc >= 0) return rc;
    }
    return snakesim::app::RunGuiOrHeadless(window);
  } catch (const snakesim::InputError& e) {
    std::cerr << "snakesim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "snakesim: internal error: " << e.what() << "\n";
    return 1;
  }
}
