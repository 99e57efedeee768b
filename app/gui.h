#pragma once
// `snakesim gui [SCENARIO]` and what `snakesim` alone does: the interactive window, or — with no display —
// the default scenario headless.
#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace snakesim::app {

Action AddGuiCommand(CLI::App& app);
// `snakesim render`: the UI rendered headless (OSMesa) into a PNG (app/cmd_render.cpp).
Action AddRenderCommand(CLI::App& app);
// `snakesim script FILE`: a scripted session, in the window or headless (app/cmd_script.cpp).
Action AddScriptCommand(CLI::App& app);
// `snakesim plot TRACE.csv --out fig.png`: the paper's panels, headless (app/cmd_plot.cpp).
Action AddPlotCommand(CLI::App& app);
// No subcommand: the window with the default scenario, or the headless default run without a display.
int RunGuiOrHeadless();

}  // namespace snakesim::app
