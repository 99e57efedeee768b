#pragma once
// `snakesim gui [SCENARIO]` and what `snakesim` alone does: the interactive window, or — with no display —
// the default scenario headless.
#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/window_glfw.h"

namespace snakesim::app {

Action AddGuiCommand(CLI::App& app);
// `snakesim render`: the UI rendered headless (OSMesa) into a PNG (app/cmd_render.cpp).
Action AddRenderCommand(CLI::App& app);
// `snakesim script FILE`: a scripted session, in the window or headless (app/cmd_script.cpp).
Action AddScriptCommand(CLI::App& app);
// `snakesim replay TRACE`: a recorded trace on the timeline, in the window or as a video (app/cmd_replay.cpp).
Action AddReplayCommand(CLI::App& app);
// `snakesim plot TRACE.csv --out fig.png`: the paper's panels, headless (app/cmd_plot.cpp).
Action AddPlotCommand(CLI::App& app);
// No subcommand: the window with the default scenario, or the headless default run without a display.
int RunGuiOrHeadless(const GuiOptions& opt = {});
// `snakesim --width 800 --height 500` (no subcommand): the window's size, as `gui --width/--height`.
void AddWindowSizeOptions(CLI::App& app, GuiOptions* opt);

}  // namespace snakesim::app
