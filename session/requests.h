#pragma once
// Requests the UI posts while it draws; the loop applies them between control steps (style.md: the UI never
// reaches into the simulation mid-step). Each is a plain struct; ApplyRequests runs them in order.
#include <Eigen/Core>
#include <string>
#include <variant>
#include <vector>

#include "io/trace_writer.h"
#include "sim/controller_gains.h"
#include "sim/operator_reference.h"
#include "sim/scenario.h"

namespace snakesim {

class Session;

struct SetJointFailed {
  int joint;  // 0-based
  bool failed;
};
struct ToggleJoint {
  int joint;
};
struct ScheduleFailure {
  int joint;
  double at;
  bool fail = true;
};
struct CancelScheduled {
  int index;
};
struct SetGains {
  ControllerGains gains;
};
struct SetControlPeriod {  // [s], snapped to whole plant steps (Session::set_control_period)
  double period;
};
struct ResetRun {};
struct RebuildRun {  // plant, friction, n or the scenario changed: a new Simulation (a reset)
  Scenario scenario;
};
struct StepOnce {       // while paused: whole control steps
  double seconds = 0.;  // how much sim time: rounded to control steps, at least one (0: one step)
};
struct UseOperator {
  OperatorCommand command;
};
struct UseScripted {
  int source;
};
struct SetOperatorCommand {
  OperatorCommand command;
};
struct SetTarget {  // steer the operator reference towards a world point
  Eigen::Vector2d point;
};
struct ClearTarget {};
struct ExportSession {
  std::string dir;
  // true: dir is the output folder (session/output_dir.h), and the export goes to a new timestamped folder
  // in it, dir/PREFIX-20261217-214012[-2]/, never over an earlier one
  bool timestamped = false;
  std::string prefix = "session";
  TraceExportOptions trace = {};  // trace.csv (default) or trace.h5, every k-th step, or none
};

// The timeline (session/timeline.h): rebuild the run at row `row` of its record (the state after that many
// control steps) by resimulating its inputs from t = 0, and continue from there.
struct ResumeFrom {
  long row;
};

using Request = std::variant<SetJointFailed, ToggleJoint, ScheduleFailure, CancelScheduled, SetGains,
                             SetControlPeriod, ResetRun, RebuildRun, StepOnce, UseOperator, UseScripted,
                             SetOperatorCommand, SetTarget, ClearTarget, ExportSession, ResumeFrom>;

struct RequestQueue {
  std::vector<Request> items;
  void post(Request r) { items.push_back(std::move(r)); }
  bool empty() const { return items.empty(); }
};

// Applies and clears the queue. Returns one message per request worth telling the user about
// ("exported out/session/trace.csv", "scenario changed: run reset", errors, ...). Errors start with one of
// the prefixes IsErrorMessage knows.
bool IsErrorMessage(const std::string& message);
std::vector<std::string> ApplyRequests(Session& session, RequestQueue& queue);

}  // namespace snakesim
