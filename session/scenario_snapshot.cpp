#include "session/scenario_snapshot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <limits>
#include <variant>

#include "io/atomic_file.h"
#include "io/scenario_json.h"
#include "io/trace_csv.h"
#include "session/output_dir.h"
#include "session/timeline.h"

namespace snakesim {

namespace {

struct SnapshotOverride {
  double t;
  int joint;
  int value;         // 1 fail, 0 repair, −1 toggle
  FailureSpec spec;  // the mode and parameters it fails with
};

}  // namespace

std::vector<FailureSpec> SessionFailures(const Session& s) {
  const int joints = s.scenario().robot.n - 1;
  const double inf = std::numeric_limits<double>::infinity();
  // The overrides in the order they acted: the log's inputs (applied before the step they are stamped
  // with), then at each step the schedule firing inside Session::step.
  std::vector<SnapshotOverride> ov;
  std::vector<std::pair<double, SnapshotOverride>> fired;
  const InputLog& log = s.input_log();
  std::vector<Request> requests = log.prologue;
  std::vector<double> times(log.prologue.size(), 0.);
  for (const LoggedInput& in : log.inputs) {
    requests.push_back(in.request);
    times.push_back(in.t);
  }
  // Scheduled failures fire at the first step start t with t + 1e-12 >= at (Session::fire_schedule).
  for (const ScheduledFailure& f : s.schedule()) {
    const double t = f.done ? f.fired_t : f.at;
    fired.push_back({t, {t, f.joint, f.fail ? 1 : 0, f.spec}});
  }
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const double t = times[i];
    if (const auto* q = std::get_if<SetJointFailed>(&requests[i]))
      ov.push_back({t, q->joint, q->failed ? 1 : 0, q->spec});
    else if (const auto* q = std::get_if<ToggleJoint>(&requests[i]))
      ov.push_back({t, q->joint, -1, q->spec});
  }
  // Merge: at equal times the requests act first.
  std::stable_sort(fired.begin(), fired.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<SnapshotOverride> all;
  std::size_t fi = 0;
  for (const SnapshotOverride& o : ov) {
    for (; fi < fired.size() && fired[fi].first < o.t; ++fi) all.push_back(fired[fi].second);
    all.push_back(o);
  }
  for (; fi < fired.size(); ++fi) all.push_back(fired[fi].second);

  std::vector<FailureSpec> out;
  for (int j = 0; j < joints; ++j) {
    double first = inf;
    for (const SnapshotOverride& o : all)
      if (o.joint == j) {
        first = o.t;
        break;
      }
    // The scenario's own intervals, up to the first override.
    auto own_failed = [&](double t) {
      for (const FailureSpec& f : s.scenario().failures)
        if (f.joint == j && t >= f.at && t < f.until) return true;
      return false;
    };
    for (const FailureSpec& f : s.scenario().failures)
      if (f.joint == j && f.at < first) {
        FailureSpec g = f;
        g.until = std::min(f.until, first);
        out.push_back(g);
      }
    // Then the overrides: a constant state from each to the next (a live failure starts when it acts, so
    // a lock jams where the joint was then: its angle stays NaN).
    const auto entry = [j](const FailureSpec& spec, double from, double to) {
      FailureSpec g = spec;
      g.joint = j, g.at = from, g.until = to;
      g.angle = std::numeric_limits<double>::quiet_NaN();
      return g;
    };
    bool failed = false;
    double since = 0.;
    bool started = false;
    FailureSpec current;
    for (const SnapshotOverride& o : all) {
      if (o.joint != j) continue;
      const bool before = started ? failed : own_failed(o.t);
      const bool now = o.value < 0 ? !before : o.value == 1;
      // Failing a failed joint again starts a new failure (Simulation::set_joint_failure), which only
      // differs from the one before when a mode other than free is involved.
      const bool again = started && failed && o.value == 1 &&
                         !(o.spec.mode == FailureMode::kFree && current.mode == FailureMode::kFree);
      if (started && failed && (!now || again) && o.t > since) out.push_back(entry(current, since, o.t));
      if (now && (!started || !failed || again)) since = o.t, current = o.spec;
      failed = now;
      started = true;
    }
    if (started && failed) out.push_back(entry(current, since, inf));
  }
  // Drop empty intervals and sort by joint, then time (the file's order).
  out.erase(std::remove_if(out.begin(), out.end(), [](const FailureSpec& f) { return !(f.until > f.at); }),
            out.end());
  std::stable_sort(out.begin(), out.end(), [](const FailureSpec& a, const FailureSpec& b) {
    return a.joint != b.joint ? a.joint < b.joint : a.at < b.at;
  });
  return out;
}

namespace {

// What the saved file holds, generated: the session it came from and what changed live.
std::string SessionDescription(const Session& s, const Scenario& sc, const std::vector<std::string>& notes) {
  const std::vector<Obstacle>& w = sc.plant.world.obstacles;
  int added = 0, removed = 0, present = 0;
  for (const Obstacle& o : w) {
    added += o.from > 0.;
    removed += std::isfinite(o.until);
    present += ObstacleActive(o, s.sim().time());
  }
  std::string d = fmt::format("Saved from a snakesim session of '{}' at t = {:.2f} s. World: {} obstacle{}",
                              s.scenario().name, s.sim().time(), w.size(), w.size() == 1 ? "" : "s");
  if (added || removed)
    d += fmt::format(" ({} added and {} deleted during the session, each with its time; {} there at the end)", added,
                     removed, present);
  d += fmt::format(". {} failure interval{}", sc.failures.size(), sc.failures.size() == 1 ? "" : "s");
  d += fmt::format("; control period {:g} s", sc.control_dt());
  if (!notes.empty()) {
    d += ". Not held exactly: ";
    for (std::size_t i = 0; i < notes.size(); ++i) d += (i ? "; " : "") + notes[i];
  }
  if (!s.scenario().description.empty()) d += ". The scenario it started from: " + s.scenario().description;
  return d;
}

}  // namespace

Scenario SessionScenario(const Session& s, std::vector<std::string>* notes) {
  Scenario sc = s.scenario();
  sc.failures = SessionFailures(s);
  std::vector<std::string> n;
  const InputLog& log = s.input_log();
  // Gains and the period set live (carried over by a reset, or set during the run): the ones in force.
  bool live_gains = false, live_period = false;
  for (const Request& r : log.prologue) {
    live_gains |= std::holds_alternative<SetGains>(r);
    live_period |= std::holds_alternative<SetControlPeriod>(r);
  }
  for (const LoggedInput& in : log.inputs) {
    live_gains |= std::holds_alternative<SetGains>(in.request);
    live_period |= std::holds_alternative<SetControlPeriod>(in.request);
  }
  if (live_gains && s.gains_supported()) sc.gains = s.gains();
  if (live_period) sc.control_period = s.control_dt();
  bool steered = false, dragged = false, gains = false, period = false, stops = false, moved = false;
  for (const LoggedInput& in : log.inputs) {
    const Request& r = in.request;
    const bool mid = in.step > 0;
    steered |= std::holds_alternative<UseOperator>(r) || std::holds_alternative<UseScripted>(r) ||
               std::holds_alternative<SetOperatorCommand>(r) || std::holds_alternative<SetTarget>(r) ||
               std::holds_alternative<ClearTarget>(r);
    dragged |= std::holds_alternative<SetDrag>(r);
    gains |= mid && std::holds_alternative<SetGains>(r);
    period |= mid && std::holds_alternative<SetControlPeriod>(r);
    // Obstacles added and deleted live keep their times (world.obstacles[].from, .until); moves do not.
    moved |= std::holds_alternative<MoveObstacle>(r);
    stops |= mid && std::holds_alternative<SetJointLimits>(r);
  }
  for (const Request& r : log.prologue)
    steered |= std::holds_alternative<UseOperator>(r) || std::holds_alternative<UseScripted>(r);
  if (s.reference_mode() == ReferenceMode::kOperator &&
      s.scenario().reference.kind != ReferenceKind::kOperator)
    steered = true;
  if (steered)
    n.push_back("the reference chosen or steered live is not in the file (it has the scenario's reference)");
  if (steered && s.scenario().reference.kind == ReferenceKind::kOperator && s.operator_reference()) {
    // An operator scenario keeps the command in force now.
    sc.reference.speed = s.operator_command().speed;
    sc.reference.turn_rate = s.operator_command().turn_rate;
  }
  if (dragged) n.push_back("drags are not in the file");
  if (gains) n.push_back("gains changed during the run: the file has those in force now, from t = 0");
  if (period) n.push_back("the control period changed during the run: the file has the one now, from t = 0");
  if (moved)
    n.push_back("obstacles moved during the run are in the file at their place now, over their whole time");
  if (stops) n.push_back("joint stops changed during the run: the file has them as they are now, from t = 0");
  sc.name = s.scenario().name + "-session";
  sc.source.clear();
  sc.description = SessionDescription(s, sc, n);
  if (notes) *notes = n;
  return sc;
}

std::string SaveSessionScenario(const Session& s, const std::string& dir) {
  if (dir.empty()) return "save failed: no output folder set";
  try {
    std::vector<std::string> notes;
    const Scenario sc = SessionScenario(s, &notes);
    std::filesystem::create_directories(dir);
    const std::string path =
        std::filesystem::absolute(UniqueOutputPath(dir, "scenario", ".json", std::time(nullptr))).string();
    WriteFileAtomically(path, ScenarioToJson(sc).dump(2) + "\n");
    std::string m = "saved the scenario as " + path;
    for (const std::string& note : notes) m += "; " + note;
    return m;
  } catch (const std::exception& e) {
    return std::string("save failed: ") + e.what();
  }
}

}  // namespace snakesim
