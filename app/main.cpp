// snakesim: the command-line entry point. With no subcommand it opens the interactive window (or, with no
// display, runs the default scenario headless).
#include <CLI/CLI.hpp>
#include <iostream>
#include <vector>

#include "app/commands.h"
#include "app/gui.h"
#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "io/version.h"

int main(int argc, char** argv) {
  snakesim::InstallInterruptCleanup();  // SIGINT/SIGTERM: remove the unfinished *.tmp.<pid> files, exit
                                        // 130/143
  // The name is fixed (not argv[0]), so that --help reads the same wherever the executable is: the generated
  // pages docs/cli/*.md and the man page are made from it.
  CLI::App app{"snakesim: head-trajectory tracking control of a planar snake robot", "snakesim"};
  app.require_subcommand(0, 1);
  // "snakesim 0.1.0 (git 1a2b3c4)": io/version.h (help2man reads the version from this line).
  app.set_version_flag("--version", std::string("snakesim ") + snakesim::SnakesimVersion(),
                       "Print the version and exit");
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
  actions.push_back(snakesim::app::AddReplayCommand(app));  // issue 13: replay a trace
  actions.push_back(snakesim::app::AddReproduceCommand(app));
  actions.push_back(snakesim::app::AddAtlasCommand(app));
  actions.push_back(snakesim::app::AddMergeCommand(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are CLI11 "errors" with exit code 0. Every other one is a usage error: exit 2
    // (README) with the prefix of snakesim's other errors; CLI11's message names the option and the value
    // ("--duration: Value -1 not in range [0 - 1e+07]"). CLI11's own codes (105, 106, 109…) are not used.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "snakesim: error: " << e.what() << "\n"
              << "Run 'snakesim --help' (or 'snakesim COMMAND --help') for the options.\n";
    return 2;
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
