#include "session/requests.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>

#include "session/output_dir.h"
#include "session/scenario_snapshot.h"
#include "session/session.h"
#include "session/timeline.h"

namespace snakesim {

namespace {

// The gains a user edits live (K_w1, K_w2, K_φ, the serpenoid, the torque limit) agree.
bool SameGains(const ControllerGains& a, const ControllerGains& b) {
  return a.K_w1 == b.K_w1 && a.K_w2 == b.K_w2 && a.K_phi.size() == b.K_phi.size() && a.K_phi == b.K_phi &&
         a.serpenoid.alpha == b.serpenoid.alpha && a.serpenoid.v == b.serpenoid.v &&
         a.serpenoid.T == b.serpenoid.T && a.torque_limit == b.torque_limit;
}

}  // namespace

std::string GainsRefused(const std::string& why) { return "not applied: gains: " + why; }

namespace {

// One function per request (RequestQueue: ApplyRequests visits them in order).
std::string Do(Session& s, const SetJointFailed& q) { return s.set_joint_failed(q.joint, q.failed, q.spec); }

// " (locked)" after a failure in a mode other than free.
std::string ModeNote(bool fail, const FailureSpec& spec) {
  return fail && spec.mode != FailureMode::kFree ? std::string(" (") + LabelOf(spec.mode) + ")"
                                                 : std::string();
}

std::string Do(Session& s, const ToggleJoint& q) {
  const std::string err = s.toggle_joint(q.joint, q.spec);
  if (!err.empty()) return err;
  return fmt::format("joint {} {}{}", q.joint + 1, s.joint_failed(q.joint) ? "failed" : "repaired",
                     ModeNote(s.joint_failed(q.joint), q.spec));
}

std::string Do(Session& s, const ScheduleFailure& q) {
  s.schedule().push_back({q.joint, q.at, q.fail, false, q.spec});
  return fmt::format("joint {} will be {}{} at t = {:.2f} s", q.joint + 1, q.fail ? "failed" : "repaired",
                     ModeNote(q.fail, q.spec), q.at);
}

std::string Do(Session& s, const CancelScheduled& q) {
  auto& v = s.schedule();
  if (q.index >= 0 && q.index < static_cast<int>(v.size())) v.erase(v.begin() + q.index);
  return std::string();
}

std::string Do(Session& s, const SetGains& q) {
  const std::string e = s.set_gains(q.gains);
  return e.empty() ? e : GainsRefused(e);
}

std::string Do(Session& s, const SetControlPeriod& q) {
  s.set_control_period(q.period);
  return std::string();
}

std::string Do(Session& s, const ResetRun&) {
  s.reset();
  if (s.gains_supported() && !SameGains(s.gains(), s.built_gains()))
    return std::string("reset to t = 0; the gains changed live are kept (not the scenario's)");
  return std::string("reset to t = 0");
}

std::string Do(Session& s, const RebuildRun& q) {
  const std::string err = ValidateScenario(q.scenario);
  if (!err.empty()) return "not applied: " + err;
  s.rebuild(q.scenario);
  return fmt::format("scenario '{}' rebuilt: run reset", q.scenario.name);
}

std::string Do(Session& s, const StepOnce& q) {
  const long n = std::max(1L, std::lround(q.seconds / s.control_dt()));
  for (long k = 0; k < n && s.step(); ++k) {
  }
  return std::string();
}

std::string Do(Session& s, const UseOperator& q) {
  s.use_operator(q.command);
  return std::string("operator reference, restarted at the head");
}

std::string Do(Session& s, const UseScripted& q) {
  s.use_scripted(q.source);
  return fmt::format("scripted reference '{}', restarted at the head", s.sources()[q.source].label);
}

std::string Do(Session& s, const SetOperatorCommand& q) {
  s.set_operator_command(q.command);
  return std::string();
}

std::string Do(Session& s, const SetTarget& q) {
  if (!s.operator_reference()) s.use_operator(s.operator_command());
  s.operator_reference()->set_target(q.point);
  return std::string();
}

std::string Do(Session& s, const ClearTarget&) {
  if (s.operator_reference()) s.set_operator_command(s.operator_command());
  return std::string();
}

std::string Do(Session& s, const ResumeFrom& q) { return s.begin_resume(q.row, q.background); }

std::string Do(Session& s, const SetRecordCap& q) {
  s.set_record_cap_mb(q.mb);
  return fmt::format("the record's cap is {:.0f} MB", q.mb);
}

std::string Do(Session& s, const CancelResume&) {
  s.cancel_resume();
  return std::string();
}

std::string Do(Session& s, const SetDrag& q) {
  const bool grabbed = s.drag().has_value();
  const std::string err = s.set_drag(q.perturbation);
  if (!err.empty()) return "not applied: " + err;
  return grabbed ? std::string() : fmt::format("dragging link {}", q.perturbation.link + 1);
}

std::string Do(Session& s, const AddObstacle& q) {
  std::vector<Obstacle> w = s.scenario().plant.world.obstacles;
  w.push_back(q.obstacle);
  w.back().from = std::max(q.obstacle.from, s.sim().time());  // there from now on
  const std::string err = s.set_obstacles(w);
  if (!err.empty()) return "not applied: " + err;
  return q.obstacle.type == Obstacle::Type::kCircle
             ? fmt::format("obstacle {} added: circle at ({:.2f}, {:.2f}) m, r = {:.2f} m", w.size(),
                           q.obstacle.x, q.obstacle.y, q.obstacle.r)
             : fmt::format("obstacle {} added: box at ({:.2f}, {:.2f}) m, {:.2f} × {:.2f} m", w.size(),
                           q.obstacle.x, q.obstacle.y, q.obstacle.w, q.obstacle.h);
}

std::string Do(Session& s, const MoveObstacle& q) {
  std::vector<Obstacle> w = s.scenario().plant.world.obstacles;
  if (q.index < 0 || q.index >= static_cast<int>(w.size()))
    return fmt::format("not applied: no obstacle {}", q.index + 1);
  w[q.index].x = q.centre.x();
  w[q.index].y = q.centre.y();
  const std::string err = s.set_obstacles(w);
  return err.empty() ? std::string() : "not applied: " + err;
}

std::string Do(Session& s, const RemoveObstacle& q) {
  std::vector<Obstacle> w = s.scenario().plant.world.obstacles;
  if (q.index < 0 || q.index >= static_cast<int>(w.size()) || !ObstacleActive(w[q.index], s.sim().time()))
    return fmt::format("not applied: no obstacle {}", q.index + 1);
  // Gone from now on: kept in the world with its end time (the record, a replay and a saved
  // scenario show it until then), or dropped if it was never there during a step.
  if (w[q.index].from >= s.sim().time())
    w.erase(w.begin() + q.index);
  else
    w[q.index].until = s.sim().time();
  const std::string err = s.set_obstacles(w);
  if (!err.empty()) return "not applied: " + err;
  return fmt::format("obstacle {} deleted", q.index + 1);
}

std::string Do(Session& s, const SetJointLimits& q) {
  const std::string err = s.set_joint_limits(q.on, q.limit);
  if (!err.empty()) return "not applied: " + err;
  return q.on ? fmt::format("joint stops at ±{:.1f}° (live)", q.limit * 180. / M_PI)
              : std::string("joint stops off (live)");
}

std::string Do(Session& s, const SaveScenario& q) { return SaveSessionScenario(s, q.dir); }

std::string Do(Session& s, const ReleaseDrag&) {
  const bool grabbed = s.drag().has_value();
  s.set_drag(std::nullopt);
  return grabbed ? std::string("drag released") : std::string();
}

std::string Do(Session& s, const ExportSession& q) {
  std::string tp, mp;
  if (q.timestamped && q.dir.empty()) return std::string("export failed: no output folder set");
  const std::string dir = q.timestamped ? UniqueOutputPath(q.dir, q.prefix, "", std::time(nullptr)) : q.dir;
  const std::string err = s.export_to(dir, q.trace, &tp, &mp);
  if (!err.empty()) return "export failed: " + err;
  if (q.timestamped)
    return fmt::format("exported {}/ ({}, metrics.json, {} rows, t = {:.2f} s)", dir,
                       tp.empty() ? std::string("no trace") : std::filesystem::path(tp).filename().string(),
                       s.rows(), s.sim().time());
  if (tp.empty()) return fmt::format("exported {} (no trace)", mp);
  return fmt::format("exported {} and {} ({} rows)", tp, mp, s.rows());
}

std::string Apply(Session& s, const Request& r) {
  return std::visit([&s](const auto& q) { return Do(s, q); }, r);
}

}  // namespace

bool IsErrorMessage(const std::string& m) {
  for (const char* p :
       {"export failed", "not applied", "screenshot failed", "save failed", "resume failed", "error"})
    if (m.rfind(p, 0) == 0) return true;
  return false;
}

std::vector<std::string> ApplyRequests(Session& session, RequestQueue& queue) {
  std::vector<std::string> messages;
  std::size_t done = 0;
  for (const Request& r : queue.items) {
    session.record_input(r);  // the timeline's input log (session/input_log.h), before it acts
    std::string m = Apply(session, r);
    if (!m.empty()) messages.push_back(std::move(m));
    ++done;
    if (session.resuming()) break;  // a resume in the background: the rest waits for its result
  }
  queue.items.erase(queue.items.begin(), queue.items.begin() + static_cast<long>(done));
  return messages;
}

}  // namespace snakesim
