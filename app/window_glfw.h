#pragma once
// The interactive window: GLFW + OpenGL 3.3 core, Dear ImGui, and the loop
//   poll → ui::DrawFrame → render → (screenshot) → swap → AdvanceFrame (requests, then sim steps).
#include <memory>
#include <string>

namespace snakesim {
struct Scenario;
}

namespace snakesim::app {

struct GuiOptions {
  std::string scenario = "default";
  std::string dump_state;     // write the state JSON here every 0.1 s and at exit ("" = never)
  double quit_after = 0.;     // quit after this many wall seconds (0 = never)
  int width = 0, height = 0;  // window size (0 = the saved one, else 1280×800)
  bool paused = false;        // start paused
  std::string script;         // replay this script (ui/script.h) at a fixed 1/60 s per frame, then quit
  std::string out_dir;        // the script's screenshots are relative to it; trace + metrics at the end
  std::string replay;         // `snakesim replay`: this trace is the session's record (nothing simulated)
  std::shared_ptr<const Scenario> replay_scenario;  // and the scenario that drew it (instead of `scenario`)
  double record_cap_mb = 1024.;   // the record's cap on disk (session/record.h; the Export panel sets it)
  double keyframe_period = 1.;    // [s] between keyframes (0: none; a resume resimulates from t = 0)
};

constexpr int kNoDisplay = -100;  // RunWindow could not open a window: no display, or no OpenGL 3.3

// The exit code, or kNoDisplay (with *why set) when there is no window to open.
int RunWindow(const GuiOptions& options, std::string* why);

}  // namespace snakesim::app
