#include "ui/script.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/json_reader.h"
#include "ui/commands.h"
#include "ui/keys.h"

namespace snakesim::ui {

namespace {

struct VerbSpec {
  const char* verb;
  int min_args, max_args;
};
constexpr VerbSpec kVerbs[] = {
    {"key", 1, 1},          {"hold", 2, 2},        {"move", 2, 2},        {"move_world", 2, 2},
    {"click", 2, 3},        {"click_world", 2, 3}, {"click_joint", 1, 1}, {"drag", 4, 5},
    {"fail", 1, 1},         {"repair", 1, 1},      {"gain", 2, 100},      {"reference", 1, 3},
    {"command", 2, 2},      {"target", 2, 2},      {"play", 0, 0},        {"pause", 0, 0},
    {"speed", 1, 1},        {"screenshot", 1, 1},  {"export", 1, 1},      {"end", 0, 0},
    {"click_widget", 1, 1}, {"open", 0, 6},        {"schedule", 2, 3},    {"show", 2, 2},
    {"tab", 1, 1},
};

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

double Number(const ScriptAction& a, std::size_t i, const std::string& file) {
  try {
    std::size_t used = 0;
    const double v =
        a.args.at(i) == "inf" ? std::numeric_limits<double>::infinity() : std::stod(a.args.at(i), &used);
    if (a.args[i] != "inf" && used != a.args[i].size()) throw std::invalid_argument("trailing");
    return v;
  } catch (const std::exception&) {
    throw InputError(fmt::format("{}:{}: {}: '{}' is not a number", file, a.line, a.verb, a.args.at(i)));
  }
}

int Button(const ScriptAction& a, std::size_t i, const std::string& file) {
  if (a.args.size() <= i || a.args[i] == "left") return 0;
  if (a.args[i] == "right") return 1;
  if (a.args[i] == "middle") return 2;
  throw InputError(fmt::format("{}:{}: button '{}' (left, right, middle)", file, a.line, a.args[i]));
}

}  // namespace

Script ParseScript(const std::string& text, const std::string& file) {
  Script s;
  s.file = file;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    ScriptAction a;
    a.line = n;
    std::string at;
    if (!(words >> at)) continue;
    if (at == "scenario") {
      if (!(words >> s.scenario)) throw InputError(fmt::format("{}:{}: scenario NAME", file, n));
      continue;
    }
    if (!(words >> a.verb)) throw InputError(fmt::format("{}:{}: expected 'TIME VERB ARGS'", file, n));
    for (std::string w; words >> w;) a.args.push_back(w);
    a.args.insert(a.args.begin(), at);
    a.at = Number(a, 0, file);
    a.args.erase(a.args.begin());
    if (!(a.at >= 0.) || !std::isfinite(a.at))
      throw InputError(fmt::format("{}:{}: bad time '{}'", file, n, at));
    const VerbSpec* spec = nullptr;
    for (const VerbSpec& v : kVerbs)
      if (a.verb == v.verb) spec = &v;
    if (!spec) throw InputError(fmt::format("{}:{}: unknown action '{}'", file, n, a.verb));
    const int k = static_cast<int>(a.args.size());
    if (k < spec->min_args || k > spec->max_args)
      throw InputError(fmt::format("{}:{}: {} takes {}…{} arguments, got {}", file, n, a.verb, spec->min_args,
                                   spec->max_args, k));
    ViewOptions probe;
    if (a.verb == "show" && (!ViewFlag(probe, a.args[0]) || (a.args[1] != "on" && a.args[1] != "off")))
      throw InputError(fmt::format("{}:{}: show grid|trail|reference|ghost|friction|follow on|off", file, n));
    if (a.verb == "schedule" && a.args.size() == 3 && a.args[2] != "fail" && a.args[2] != "repair")
      throw InputError(fmt::format("{}:{}: schedule K AT [fail|repair]", file, n));
    if (a.verb == "key" || a.verb == "hold") {
      std::string name = a.args[0];
      if (name.rfind("ctrl+", 0) == 0) name = name.substr(5);
      if (key::FromName(name) < 0)
        throw InputError(fmt::format("{}:{}: unknown key '{}'", file, n, a.args[0]));
    }
    s.actions.push_back(a);
  }
  std::stable_sort(s.actions.begin(), s.actions.end(),
                   [](const ScriptAction& x, const ScriptAction& y) { return x.at < y.at; });
  s.end = s.actions.empty() ? 0. : s.actions.back().at + ScriptPlayer::kFrame;
  for (const ScriptAction& a : s.actions)
    if (a.verb == "end") {
      s.end = a.at;
      break;
    }
  return s;
}

Script LoadScript(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the script");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseScript(ss.str(), path);
}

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
  auto num = [&](std::size_t i) { return Number(a, i, f); };
  auto to_screen = [&](double x, double y) {
    return ImVec2(static_cast<float>(ui.view.to_screen({x, y}).x()),
                  static_cast<float>(ui.view.to_screen({x, y}).y()));
  };
  auto joint = [&](std::size_t i) {
    const int k = static_cast<int>(num(i));
    if (k < 1 || k > s.scenario().robot.n - 1)
      throw InputError(fmt::format("{}:{}: joint {} (1 … {})", f, a.line, k, s.scenario().robot.n - 1));
    return k - 1;
  };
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
    queue_click(ImVec2(static_cast<float>(num(0)), static_cast<float>(num(1))), Button(a, 2, f));
  } else if (v == "click_world") {
    queue_click(to_screen(num(0), num(1)), Button(a, 2, f));
  } else if (v == "click_joint") {
    const Eigen::Vector2d p = JointScreenPositions(ui.view, s)[joint(0)];
    queue_click(ImVec2(static_cast<float>(p.x()), static_cast<float>(p.y())), 0);
  } else if (v == "drag") {
    const ImVec2 p0(static_cast<float>(num(0)), static_cast<float>(num(1)));
    const ImVec2 p1(static_cast<float>(num(2)), static_cast<float>(num(3)));
    const int b = Button(a, 4, f);
    steps_.push_back({p0, -1});
    for (int i = 0; i <= 10; ++i)
      steps_.push_back({ImVec2(p0.x + (p1.x - p0.x) * i / 10.f, p0.y + (p1.y - p0.y) * i / 10.f), b});
    steps_.push_back({p1, -1});
  } else if (v == "fail" || v == "repair") {
    q.post(SetJointFailed{joint(0), v == "fail"});
  } else if (v == "gain") {
    ControllerGains g = s.gains();
    const std::string& name = a.args[0];
    const std::size_t k = a.args.size() - 1;
    auto vec3 = [&](Eigen::Vector3d& d) {
      if (k != 3) throw InputError(fmt::format("{}:{}: {} takes 3 values (x, y, θ)", f, a.line, name));
      d = Eigen::Vector3d(num(1), num(2), num(3));
    };
    if (name == "K_w1")
      vec3(g.K_w1);
    else if (name == "K_w2")
      vec3(g.K_w2);
    else if (name == "K_phi") {
      const int joints = s.scenario().robot.n - 1;
      if (k != 1 && static_cast<int>(k) != joints)
        throw InputError(fmt::format("{}:{}: K_phi takes 1 or {} values", f, a.line, joints));
      g.K_phi.resize(joints);
      for (int j = 0; j < joints; ++j) g.K_phi(j) = num(k == 1 ? 1 : 1 + j);
    } else if (k != 1)
      throw InputError(fmt::format("{}:{}: {} takes one value", f, a.line, name));
    else if (name == "alpha")
      g.serpenoid.alpha = num(1);
    else if (name == "v")
      g.serpenoid.v = num(1);
    else if (name == "T")
      g.serpenoid.T = num(1);
    else if (name == "period")
      g.period = num(1);
    else if (name == "torque_limit")
      g.torque_limit = num(1);
    else
      throw InputError(fmt::format("{}:{}: unknown gain '{}'", f, a.line, name));
    q.post(SetGains{g});
  } else if (v == "reference") {
    if (a.args[0] == "operator") {
      OperatorCommand c = s.operator_command();
      if (a.args.size() == 3) c = {num(1), num(2)};
      q.post(UseOperator{c});
    } else if (a.args[0] == "scripted") {
      const int src = a.args.size() > 1 ? static_cast<int>(num(1)) : 0;
      if (src < 0 || src >= static_cast<int>(s.sources().size()))
        throw InputError(
            fmt::format("{}:{}: scripted reference {} (0 … {})", f, a.line, src, s.sources().size() - 1));
      q.post(UseScripted{src});
    } else {
      throw InputError(fmt::format("{}:{}: reference operator|scripted", f, a.line));
    }
  } else if (v == "command") {
    q.post(s.operator_reference() ? Request(SetOperatorCommand{{num(0), num(1)}})
                                  : Request(UseOperator{{num(0), num(1)}}));
  } else if (v == "target") {
    q.post(SetTarget{Eigen::Vector2d(num(0), num(1))});
  } else if (v == "play" || v == "pause") {
    ui.run.playing = v == "play";
  } else if (v == "speed") {
    ui.run.speed = std::clamp(num(0), 0.05, 20.);
  } else if (v == "screenshot") {
    shots_.push_back(a.args[0]);
  } else if (v == "export") {
    q.post(ExportSession{a.args[0]});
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
