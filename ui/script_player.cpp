#include "ui/script_player.h"

#include <fmt/format.h>

#include <algorithm>

#include "io/json_reader.h"
#include "session/commands.h"
#include "session/keys.h"

namespace snakesim::ui {

namespace {

// View options a script can switch (`show NAME on|off`).
bool* ViewFlag(ViewOptions& o, const std::string& name) {
  if (name == "grid") return &o.show_grid;
  if (name == "trail") return &o.show_trail;
  if (name == "reference") return &o.show_reference;
  if (name == "ghost") return &o.show_ghost;
  if (name == "friction") return &o.show_friction;
  if (name == "follow") return &o.follow_head;
  return nullptr;
}

}  // namespace

void ScriptPlayer::queue_click(ImVec2 p, int button) {
  steps_.push_back({p, -1});  // hover first: the viewport picks the joint under the cursor
  steps_.push_back({p, button});
  steps_.push_back({p, -1});
}

void ScriptPlayer::before_frame(double t, ImGuiIO& io, UiState& ui, const Session& s, RequestQueue& q) {
  for (int k : tapped_) io.KeysDown[k] = false;
  tapped_.clear();
  if (ctrl_tap_) io.KeysDown[key::kLeftControl] = false, ctrl_tap_ = false;
  for (auto it = held_.begin(); it != held_.end();)
    if (t + 1e-9 >= it->second)
      io.KeysDown[it->first] = false, it = held_.erase(it);
    else
      ++it;
  // Mouse steps are one per frame: the actions after a pending click wait for it to finish.
  while (next_ < script_.actions.size() && script_.actions[next_].at <= t + 1e-9 && steps_.empty())
    run(script_.actions[next_++], io, ui, s, q);
  if (!steps_.empty()) {
    mouse_ = steps_.front().pos;
    for (int b = 0; b < 3; ++b) io.MouseDown[b] = steps_.front().button == b;
    mouse_set_ = true;
    steps_.pop_front();
  }
  if (mouse_set_) io.MousePos = mouse_;
  io.KeyCtrl = io.KeysDown[key::kLeftControl];
}

std::vector<std::string> ScriptPlayer::take_screenshots() {
  std::vector<std::string> v;
  v.swap(shots_);
  return v;
}

void ScriptPlayer::run(const ScriptAction& a, ImGuiIO& io, UiState& ui, const Session& s, RequestQueue& q) {
  const std::string& f = script_.file;
  auto num = [&](std::size_t i) { return ScriptNumber(a, i, f); };
  auto to_screen = [&](double x, double y) {
    return ImVec2(static_cast<float>(ui.view.to_screen({x, y}).x()),
                  static_cast<float>(ui.view.to_screen({x, y}).y()));
  };
  auto joint = [&](std::size_t i) { return ScriptJoint(a, i, f, s); };
  if (PlaySessionAction(a, f, s, ui, q)) return;
  const std::string& v = a.verb;
  if (v == "key" || v == "hold") {
    std::string name = a.args[0];
    if (name.rfind("ctrl+", 0) == 0) {
      name = name.substr(5);
      io.KeysDown[key::kLeftControl] = true;
      ctrl_tap_ = true;
    }
    const int k = key::FromName(name);
    io.KeysDown[k] = true;
    if (v == "key")
      tapped_.push_back(k);
    else
      held_.push_back({k, a.at + num(1)});
  } else if (v == "move") {
    steps_.push_back({ImVec2(static_cast<float>(num(0)), static_cast<float>(num(1))), -1});
  } else if (v == "move_world") {
    steps_.push_back({to_screen(num(0), num(1)), -1});
  } else if (v == "click") {
    queue_click(ImVec2(static_cast<float>(num(0)), static_cast<float>(num(1))), ScriptButton(a, 2, f));
  } else if (v == "click_world") {
    queue_click(to_screen(num(0), num(1)), ScriptButton(a, 2, f));
  } else if (v == "click_joint") {
    const Eigen::Vector2d p = JointScreenPositions(ui.view, s)[joint(0)];
    queue_click(ImVec2(static_cast<float>(p.x()), static_cast<float>(p.y())), 0);
  } else if (v == "drag") {
    const ImVec2 p0(static_cast<float>(num(0)), static_cast<float>(num(1)));
    const ImVec2 p1(static_cast<float>(num(2)), static_cast<float>(num(3)));
    const int b = ScriptButton(a, 4, f);
    steps_.push_back({p0, -1});
    for (int i = 0; i <= 10; ++i)
      steps_.push_back({ImVec2(p0.x + (p1.x - p0.x) * i / 10.f, p0.y + (p1.y - p0.y) * i / 10.f), b});
    steps_.push_back({p1, -1});
  } else if (v == "screenshot") {
    shots_.push_back(a.args[0]);
  } else if (v == "click_widget") {
    const auto it = ui.widgets.find(a.args[0]);
    if (it == ui.widgets.end()) {
      std::string known;
      for (const auto& w : ui.widgets) known += (known.empty() ? "" : ", ") + w.first;
      throw InputError(fmt::format("{}:{}: no widget '{}' on screen (open its section first; drawn: {})", f,
                                   a.line, a.args[0], known));
    }
    const ScreenRect& r = it->second;
    queue_click(ImVec2(r.x + 0.5f * r.w, r.y + 0.5f * r.h), 0);
  } else if (v == "open") {
    ui.open_sections = a.args;
  } else if (v == "schedule") {
    // As typed into the joints panel's schedule fields (`click_widget joints.schedule_add` adds it).
    ui.schedule_joint = joint(0);
    ui.schedule_at = num(1);
    ui.schedule_fail = a.args.size() < 3 || a.args[2] == "fail";
  } else if (v == "show") {
    *ViewFlag(ui.view_options, a.args[0]) = a.args[1] == "on";
  } else if (v == "tab") {
    ui.select_plot_tab = a.args[0];
  }
}

}  // namespace snakesim::ui
