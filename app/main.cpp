// snakesim: the command-line entry point. With no subcommand it opens the interactive window (or, with no
// display, runs the default scenario headless).
#include <malloc.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <vector>

#include "app/commands.h"
#include "app/gui.h"
#include "io/atomic_file.h"
#include "io/json_reader.h"

namespace {

// glibc's allocator hands the top of the heap back to the kernel whenever more than 128 KB of it is free
// (M_TRIM_THRESHOLD), and serves blocks above a moving threshold with mmap. The EKF's matrices at large n
// (2(n+2) squared doubles: 86 KB at n = 50, 333 KB at n = 100) are temporaries of every step, so each step
// gave their pages back and faulted them in again, zeroed: at n = 50 a quarter of the run was spent in the
// kernel and in memset. Keeping up to 64 MB of free heap, and the heap for blocks up to 32 MB, makes the
// n = 50 EKF run 2.2x faster (`snakesim run` of case1_right_turn with robot.n = 50, 1 s: 1.66 -> 0.75 s)
// at the price of resident memory staying at its peak.
void KeepFreedMemory() {
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
}

}  // namespace

int main(int argc, char** argv) {
  KeepFreedMemory();
  snakesim::InstallInterruptCleanup();  // SIGINT/SIGTERM: remove the unfinished *.tmp.<pid> files, exit
                                        // 130/143
  CLI::App app{"snakesim: head-trajectory tracking control of a planar snake robot"};
  app.require_subcommand(0, 1);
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
    return snakesim::app::RunGuiOrHeadless();
  } catch (const snakesim::InputError& e) {
    std::cerr << "snakesim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "snakesim: internal error: " << e.what() << "\n";
    return 1;
  }
}
