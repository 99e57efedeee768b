#pragma once
// The front end's half of a scripted session (session/script.h has the format): keys, the mouse, named
// widgets, panels and view options go through ImGui's input as a person's would; the actions on the session
// alone are posted as requests by PlaySessionAction.
#include <imgui.h>

#include <deque>
#include <string>
#include <vector>

#include "session/requests.h"
#include "session/script.h"
#include "session/session.h"
#include "ui/ui_state.h"

namespace snakesim::ui {

class ScriptPlayer {
 public:
  static constexpr double kFrame = kScriptFrame;  // script time per frame [s]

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
