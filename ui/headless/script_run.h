#pragma once
// Replays a script (ui/script.h) headless: frames at 60 Hz rendered into OSMesa, the simulation advanced
// exactly speed × 1/60 s per playing frame (no wall-time budget), so a script gives the same run and the
// same pictures every time.
#include <functional>
#include <string>
#include <vector>

#include "session/session.h"
#include "ui/script_player.h"
#include "ui/ui_state.h"

namespace snakesim::ui {

struct ScriptRunOptions {
  int width = 1280, height = 800;
  float scale = 1.f;
  std::string out_dir;  // screenshots' relative paths start here; trace.csv + metrics.json at the end
  // Called with every video_every-th frame's pixels (RGBA, top row first; `script --video`): 2 gives 30 fps
  // of script time. Throwing stops the script.
  std::function<void(const std::vector<unsigned char>&)> video_frame;
  int video_every = 2;
};

struct ScriptRunResult {
  std::string error;  // "" on success
  int frames = 0;
  std::vector<std::string> screenshots;  // written
  std::string trace_path, metrics_path;
};

ScriptRunResult RunScriptHeadless(const Script& script, Session& s, UiState& ui, const ScriptRunOptions& o);
// DIR/PATH unless PATH is absolute or DIR empty.
std::string ResolveOutput(const std::string& dir, const std::string& path);

}  // namespace snakesim::ui
