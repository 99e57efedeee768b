#include "session/script.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include "io/json_reader.h"
#include "session/keys.h"

namespace snakesim {

namespace {

struct VerbSpec {
  const char* verb;
  int min_args, max_args;
};
constexpr VerbSpec kVerbs[] = {
    {"key", 1, 1},          {"hold", 2, 2},        {"move", 2, 2},        {"move_world", 2, 2},
    {"click", 2, 3},        {"click_world", 2, 3}, {"click_joint", 1, 1}, {"drag", 3, 5},
    {"fail", 1, 10},        {"repair", 1, 1},      {"gain", 2, 100},      {"reference", 1, 3},
    {"command", 2, 2},      {"target", 2, 2},      {"play", 0, 0},        {"pause", 0, 0},
    {"speed", 1, 1},        {"screenshot", 1, 1},  {"export", 1, 1},      {"end", 0, 0},
    {"click_widget", 1, 1}, {"open", 0, 6},        {"schedule", 2, 3},    {"show", 2, 2},
    {"tab", 1, 1},          {"release", 0, 0},
};

// The view options a script can switch (`show NAME on|off`).
constexpr const char* kShowNames[] = {"grid", "trail", "reference", "ghost", "friction", "follow"};

}  // namespace

double ScriptNumber(const ScriptAction& a, std::size_t i, const std::string& file) {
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

int ScriptButton(const ScriptAction& a, std::size_t i, const std::string& file) {
  if (a.args.size() <= i || a.args[i] == "left") return 0;
  if (a.args[i] == "right") return 1;
  if (a.args[i] == "middle") return 2;
  throw InputError(fmt::format("{}:{}: button '{}' (left, right, middle)", file, a.line, a.args[i]));
}

int ScriptJoint(const ScriptAction& a, std::size_t i, const std::string& file, const Session& s) {
  const int k = static_cast<int>(ScriptNumber(a, i, file));
  if (k < 1 || k > s.scenario().robot.n - 1)
    throw InputError(fmt::format("{}:{}: joint {} (1 … {})", file, a.line, k, s.scenario().robot.n - 1));
  return k - 1;
}

FailureSpec ScriptFailure(const ScriptAction& a, const std::string& file) {
  FailureSpec f;
  if (a.args.size() < 2) return f;  // `fail K`: the paper's free joint
  const std::optional<FailureMode> mode = ValueOf(FailureModes(), a.args[1]);
  if (!mode) {
    std::string best;
    int dist = 1 << 30;
    for (const EnumName<FailureMode>& m : FailureModes())
      if (const int d = EditDistance(a.args[1], m.name); d < dist) dist = d, best = m.name;
    throw InputError(fmt::format("{}:{}: fail K MODE: unknown mode '{}'{} (modes: {})", file, a.line,
                                 a.args[1], dist <= 3 ? " (did you mean '" + best + "'?)" : std::string(),
                                 NameList(FailureModes())));
  }
  f.mode = *mode;
  for (std::size_t i = 2; i < a.args.size(); ++i) {
    const std::string& w = a.args[i];
    const std::size_t eq = w.find('=');
    const std::string key = w.substr(0, eq);
    const auto known = std::find_if(FailureModeKeys().begin(), FailureModeKeys().end(),
                                    [&](const char* k) { return key == k; });
    if (eq == std::string::npos || known == FailureModeKeys().end() ||
        !FailureKeyApplies(f.mode, key.c_str())) {
      std::string keys;
      for (const char* k : FailureModeKeys())
        if (FailureKeyApplies(f.mode, k)) keys += std::string(keys.empty() ? "" : ", ") + k + "=V";
      throw InputError(fmt::format(
          "{}:{}: fail K {}: '{}': {}", file, a.line, a.args[1], w,
          keys.empty() ? std::string("this mode takes no parameters") : "parameters are " + keys));
    }
    ScriptAction one = a;
    one.args = {w.substr(eq + 1)};
    if (key == "release") {
      if (one.args[0] != "true" && one.args[0] != "false")
        throw InputError(fmt::format("{}:{}: fail K locked release=true|false", file, a.line));
      f.release = one.args[0] == "true";
      continue;
    }
    const double v = ScriptNumber(one, 0, file);
    if (key == "angle") f.angle = v;
    if (key == "release_after") f.release_after = v, f.release = true;
    if (key == "torque_scale") f.torque_scale = v;
    if (key == "torque_limit") f.torque_limit = v;
    if (key == "on") f.on = v;
    if (key == "off") f.off = v;
    if (key == "bias") f.bias = v;
  }
  if (f.mode == FailureMode::kLocked && !std::isnan(f.angle))
    throw InputError(
        fmt::format("{}:{}: fail K locked: a live lock jams the joint where it is (angle= is for a "
                    "scenario's failure at t = 0)",
                    file, a.line));
  FailureSpec check = f;
  check.joint = 0;
  if (std::string e = ValidateFailure(check, 3); !e.empty())
    throw InputError(fmt::format("{}:{}: {}", file, a.line, e.substr(e.find(':', e.find("joint")) + 2)));
  return f;
}

bool IsLinkDrag(const ScriptAction& a) {
  return a.verb == "drag" && (a.args.size() == 3 || (a.args.size() == 5 && a.args[3] == "for"));
}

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
    a.at = ScriptNumber(a, 0, file);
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
    if (a.verb == "show" &&
        (std::find(std::begin(kShowNames), std::end(kShowNames), a.args[0]) == std::end(kShowNames) ||
         (a.args[1] != "on" && a.args[1] != "off")))
      throw InputError(fmt::format("{}:{}: show grid|trail|reference|ghost|friction|follow on|off", file, n));
    if (a.verb == "schedule" && a.args.size() == 3 && a.args[2] != "fail" && a.args[2] != "repair")
      throw InputError(fmt::format("{}:{}: schedule K AT [fail|repair]", file, n));
    if (a.verb == "key" || a.verb == "hold") {
      std::string name = a.args[0];
      if (name.rfind("ctrl+", 0) == 0) name = name.substr(5);
      if (key::FromName(name) < 0)
        throw InputError(fmt::format("{}:{}: unknown key '{}'", file, n, a.args[0]));
    }
    if (a.verb == "fail") (void)ScriptFailure(a, file);
    if (a.verb == "repair" && a.args.size() > 1) throw InputError(fmt::format("{}:{}: repair K", file, n));
    if (a.verb == "drag" && a.args.size() == 4 && a.args[3] == "for")
      throw InputError(fmt::format("{}:{}: drag K X Y for SECONDS", file, n));
    s.actions.push_back(a);
    if (IsLinkDrag(a)) {
      (void)ScriptNumber(a, 0, file);
      (void)ScriptNumber(a, 1, file);
      (void)ScriptNumber(a, 2, file);
      if (a.args.size() == 5) {  // drag … for S: a release S seconds later
        const double hold = ScriptNumber(a, 4, file);
        if (!(hold >= 0.) || !std::isfinite(hold))
          throw InputError(fmt::format("{}:{}: drag … for '{}': seconds ≥ 0", file, n, a.args[4]));
        ScriptAction r;
        r.at = a.at + hold;
        r.verb = "release";
        r.line = n;
        s.actions.push_back(r);
      }
    }
  }
  std::stable_sort(s.actions.begin(), s.actions.end(),
                   [](const ScriptAction& x, const ScriptAction& y) { return x.at < y.at; });
  s.end = s.actions.empty() ? 0. : s.actions.back().at + kScriptFrame;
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

bool PlaySessionAction(const ScriptAction& a, const std::string& f, const Session& s, FrontEnd& fe,
                       RequestQueue& q) {
  auto num = [&](std::size_t i) { return ScriptNumber(a, i, f); };
  auto joint = [&](std::size_t i) { return ScriptJoint(a, i, f, s); };
  const std::string& v = a.verb;
  if (v == "fail" || v == "repair") {
    q.post(SetJointFailed{joint(0), v == "fail", v == "fail" ? ScriptFailure(a, f) : FailureSpec{}});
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
    else if (name == "period") {
      q.post(SetControlPeriod{num(1)});  // the Simulation's, not a gain (sim/simulation.h)
      return true;
    } else if (name == "torque_limit")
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
  } else if (IsLinkDrag(a)) {
    const int k = static_cast<int>(num(0));
    if (k < 1 || k > s.scenario().robot.n || k != num(0))
      throw InputError(
          fmt::format("{}:{}: drag: link {} (1 … {})", f, a.line, a.args[0], s.scenario().robot.n));
    Perturbation p = s.drag() && s.drag()->link == k - 1 ? *s.drag() : Perturbation{};
    p.link = k - 1;
    p.target = Eigen::Vector2d(num(1), num(2));
    q.post(SetDrag{p});
  } else if (v == "release") {
    q.post(ReleaseDrag{});
  } else if (v == "target") {
    q.post(SetTarget{Eigen::Vector2d(num(0), num(1))});
  } else if (v == "play" || v == "pause") {
    fe.run.playing = v == "play";
  } else if (v == "speed") {
    fe.run.speed = std::clamp(num(0), 0.05, 20.);
  } else if (v == "export") {
    q.post(ExportSession{a.args[0]});
  } else {
    return false;
  }
  return true;
}

}  // namespace snakesim
