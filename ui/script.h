#pragma once
// Scripted sessions (`snakesim script FILE`): timed actions replayed frame by frame, through the same
// input paths as a person (ImGui's mouse and keys) or as requests, in the window or headless.
//
// Format: one action per line, `AT VERB ARGS…`, AT in seconds of script time (frames at 60 Hz; the
// simulation advances speed × 1/60 s per frame while playing, so at 1× script time is sim time); `#`
// starts a comment. Actions at the same time run in file order. Screen coordinates are window pixels.
// A line `scenario NAME` (no time) names the scenario to run (default: "default").
//   key K                 press and release key K (ui/keys.h names; "ctrl+e" holds Ctrl)
//   hold K S              hold key K for S seconds
//   move X Y              move the mouse to a screen point        move_world X Y   … to a world point [m]
//   click X Y [B]         click (B = left, right, middle)         click_world X Y [B]
//   click_joint K         click joint K (1-based) where it is on screen now
//   drag X0 Y0 X1 Y1 [B]  press, move over 10 frames, release
//   fail K / repair K     joint K (1-based) through the joints panel's request
//   gain NAME V…          K_w1 x y θ | K_w2 x y θ | K_phi v (all) or v_1 … v_{n−1} | alpha | v | T |
//                         period | torque_limit (inf = none)
//   reference operator [U W] | reference scripted [INDEX]   switch (restarted at the head)
//   command U W           operator command [m/s, rad/s]       target X Y   steering target [m]
//   play | pause | speed S
//   screenshot FILE       the next rendered frame, as PNG     export DIR   trace.csv + metrics.json
//   open SECTION…         open exactly these control sections (steering joints gains scenario view export)
//   click_widget NAME     click a named panel button where it was drawn last frame (joints.schedule_add,
//                         joints.repair_all, gains.paper_defaults, gains.scenario, scenario.apply,
//                         toolbar.play, toolbar.step, toolbar.reset, export.export)
//   schedule K AT [fail|repair]   fill the joints panel's schedule fields (then click joints.schedule_add)
//   show grid|trail|reference|ghost|friction|follow on|off    view options
//   tab tracking|errors|cost      the plots tab
//   end                   stop here (otherwise the script ends one frame after its last action)
#include <imgui.h>

#include <deque>
#include <string>
#include <vector>

#include "ui/requests.h"
#include "ui/session.h"
#include "ui/ui_state.h"

namespace snakesim::ui {

struct ScriptAction {
  double at = 0.;
  std::string verb;
  std::vector<std::string> args;
  int line = 0;
};

struct Script {
  std::string file;
  std::string scenario = "default";
  std::vector<ScriptAction> actions;  // sorted by time (stable)
  double end = 0.;                    // script time at which it stops
};

// Throws InputError naming FILE:LINE for a bad line.
Script ParseScript(const std::string& text, const std::string& file);
Script LoadScript(const std::string& path);

class ScriptPlayer {
 public:
  static constexpr double kFrame = 1. / 60.;  // script time per frame [s]

  explicit ScriptPlayer(Script script) : script_(std::move(script)) {}

  // Before ImGui::NewFrame: applies the actions due at script time t (input into io, requests into q).
  void before_frame(double t, ImGuiIO& io, UiState& ui, const Session& s, RequestQueue& q);
  // Screenshots asked for by this frame's actions: render the frame, then write them.
  std::vector<std::string> take_screenshots();
  bool done(double t) const { return t > script_.end + 1e-9 && steps_.empty(); }

 private:
  struct MouseStep {  // one frame of mouse state
    ImVec2 pos;
    int button = -1;  // held button this frame, −1 none
  };
  void run(const ScriptAction& a, ImGuiIO& io, UiState& ui, const Session& s, RequestQueue& q);
  void queue_click(ImVec2 p, int button);

  Script script_;
  std::size_t next_ = 0;
  std::deque<MouseStep> steps_;
  ImVec2 mouse_ = ImVec2(-1.f, -1.f);
  bool mouse_set_ = false;
  std::vector<std::pair<int, double>> held_;  // key, release time
  std::vector<int> tapped_;                   // released next frame
  bool ctrl_tap_ = false;
  std::vector<std::string> shots_;
};

}  // namespace snakesim::ui
