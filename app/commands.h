#pragma once
// The snakesim subcommands. Each registers its CLI11 options and returns the exit code when run.
#include <CLI/CLI.hpp>
#include <functional>

namespace snakesim::app {

using Action = std::function<int()>;

// `snakesim run SCENARIO [--plant box2d|model] [--duration S] [--out DIR]`
Action AddRunCommand(CLI::App& app);
// `snakesim sweep SCENARIO --param KEY --from A --to B --step S [--out DIR] [--plant P] [--jobs N] [--traces]`
Action AddSweepCommand(CLI::App& app);
// `snakesim table [SCENARIO…] [--plants box2d,model] [--set KEY=VALUE …] [--out DIR] [--jobs N]`
Action AddTableCommand(CLI::App& app);
// `snakesim bench [--json FILE] [--quick]`
Action AddBenchCommand(CLI::App& app);
// What `snakesim` with no subcommand does (the window, or the default scenario headless without a display).
int RunDefault();

}  // namespace snakesim::app
