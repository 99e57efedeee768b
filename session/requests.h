#pragma once
// Requests the UI posts while it draws; the loop applies them between control steps (docs/architecture.md,
// "Requests between steps": the UI never reaches into the simulation mid-step). Each is a plain struct;
// ApplyRequests runs them in order.
#include <Eigen/Core>
#include <string>
#include <variant>
#include <vector>

#include "io/trace_writer.h"
#include "sim/controller_gains.h"
#include "sim/operator_reference.h"
#include "sim/perturbation.h"
#include "sim/scenario.h"

namespace snakesim {

class Session;

// Failing a joint takes a failure mode and its parameters (sim/failures.h; spec.joint, spec.at are set
// when it is applied: the joint, now); the default is the paper's free joint.
struct SetJointFailed {
  int joint;  // 0-based
  bool failed;
  FailureSpec spec = {};
};
struct ToggleJoint {
  int joint;
  FailureSpec spec = {};  // the mode it fails with (the joints table's "fail as")
};
struct ScheduleFailure {
  int joint;
  double at;
  bool fail = true;
  FailureSpec spec = {};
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

// Drag the robot (sim/perturbation.h: a spring from a point of a link to a world target; the window's
// Ctrl + left-drag, the scripts' `drag K X Y`): grab or move the target, and let go. Box2D plant only (the
// model plant refuses, with a message). Recorded in the input log, so the timeline replays it.
struct SetDrag {
  Perturbation perturbation;
};
struct ReleaseDrag {};

// The obstacle tool (sim/world.h; Box2D plant only): add an obstacle, move obstacle `index` (0-based, in
// world.obstacles) to a new centre, or delete it. They change the session's scenario (kept by a reset, and
// in File -> Save scenario) and the running plant's world at once. Recorded in the input log.
struct AddObstacle {
  Obstacle obstacle;
};
struct MoveObstacle {
  int index;
  Eigen::Vector2d centre;  // [m]
};
struct RemoveObstacle {
  int index;
};
// Joint stops (plant.box2d.joint_limits, joint_limit: |φ_i| ≤ limit [rad]) from now on, live on the
// running Box2D plant and in the session's scenario (kept by a reset). Recorded in the input log.
struct SetJointLimits {
  bool on;
  double limit;
};

// File -> Save scenario (session/scenario_snapshot.h): the session as a scenario JSON in the output folder
// dir (a new timestamped name). Not an input of the run.
struct SaveScenario {
  std::string dir;
};

// The timeline (session/timeline.h, session/resume.h): rebuild the run at row `row` of its record from the
// nearest keyframe, and continue from there. background: the resimulation runs on a thread and the loop
// hands the result over when it is done (the window); otherwise it completes before the next request.
struct ResumeFrom {
  long row;
  bool background = false;
};
struct CancelResume {};
// The record's cap on disk [MB] (session/record.h; the Export panel): the oldest rows beyond it are dropped.
struct SetRecordCap {
  double mb;
};

using Request =
    std::variant<SetJointFailed, ToggleJoint, ScheduleFailure, CancelScheduled, SetGains, SetControlPeriod,
                 ResetRun, RebuildRun, StepOnce, UseOperator, UseScripted, SetOperatorCommand, SetTarget,
                 ClearTarget, ExportSession, ResumeFrom, SetDrag, ReleaseDrag, AddObstacle, MoveObstacle,
                 RemoveObstacle, SetJointLimits, SaveScenario, CancelResume, SetRecordCap>;

struct RequestQueue {
  std::vector<Request> items;
  void post(Request r) { items.push_back(std::move(r)); }
  bool empty() const { return items.empty(); }
};

// Applies and clears the queue. Returns one message per request worth telling the user about
// ("exported out/session/trace.csv", "scenario changed: run reset", errors, ...). Errors start with one of
// the prefixes IsErrorMessage knows.
bool IsErrorMessage(const std::string& message);
// The message of a SetGains that Session::set_gains refused: "not applied: gains: " + CheckGains' message.
std::string GainsRefused(const std::string& why);
std::vector<std::string> ApplyRequests(Session& session, RequestQueue& queue);

}  // namespace snakesim
