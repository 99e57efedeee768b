#pragma once
// One interactive session: the Simulation built from a scenario, plus what the app adds around it —
// the reference the user chose (scripted or operator), failures scheduled from the joints panel, gains
// set live, the decimated history the plots draw, the record on disk (session/record.h: a row every
// record_period, with its metrics for export) and keyframes (full snapshots every keyframe_period, from
// which the timeline resumes: session/resume.h). Plain C++: no ImGui, no GL, so tests drive it directly.
//
// Everything here runs between control steps: the UI posts requests (session/requests.h), the loop applies
// them, then calls advance() (MuJoCo simulate's discipline: docs/architecture.md, "Requests between steps").
#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/trace_writer.h"
#include "session/diagnosis_events.h"
#include "session/history.h"
#include "session/input_log.h"
#include "session/record.h"
#include "sim/metrics.h"
#include "sim/operator_reference.h"
#include "sim/simulation.h"

namespace snakesim {

enum class ReferenceMode { kScripted, kOperator };

// A scripted reference to switch to: the reference of a scenario (this one, or a registered one).
struct ScriptedSource {
  std::string label;
  Scenario scenario;
};

struct ScheduledFailure {
  int joint = 0;        // 0-based
  double at = 0.;       // sim time [s]
  bool fail = true;     // fail, or repair
  bool done = false;    // fired (re-armed by reset)
  FailureSpec spec;     // the mode it fails with (sim/failures.h)
  double fired_t = 0.;  // when it fired [s] (the start of the first step at or after `at`)
};

struct AdvanceResult {
  int steps = 0;
  double sim_seconds = 0.;
  bool limited = false;   // the wall-time budget ran out before the requested sim time was reached
  bool diverged = false;  // the run has diverged (it stays paused until reset)
};

// The record and the keyframes (docs/live_sessions.md "The record").
struct SessionOptions {
  std::string record_root;        // "" = DefaultRecordRoot() ($XDG_CACHE_HOME/snakesim)
  double record_cap_mb = 1024.;   // the record's cap on disk [MB] (oldest rows dropped beyond); ≤ 0: none
  double record_period = 0.01;    // [s] between the rows kept (≥ one control step); 0: every control step
  double keyframe_period = 1.;    // [s] between keyframes; 0: none (a resume resimulates from t = 0)
  double keyframe_dense_s = 60.;  // keyframes younger than this are all kept, older ones one per 10 s
  bool record = true;             // false: no record and no keyframes (a resume's own run)

  // Scripts and the Python module: every control step recorded, no cap, no keyframes (their exports are
  // `snakesim run`'s trace, row for row; nothing resumes them).
  static SessionOptions EveryStep() {
    SessionOptions o;
    o.record_period = 0.;
    o.record_cap_mb = 0.;
    o.keyframe_period = 0.;
    return o;
  }
};

struct SessionKeyframe;
class ResumeJob;
struct ResumeProgress;

class Session {
 public:
  // sources: scripted references offered besides the scenario's own (index 0 is always the scenario's).
  // The one from the scenario's own file is left out of sources(), and put back when another scenario is
  // loaded (rebuild), so the list offers every file but the current one.
  explicit Session(const Scenario& scenario, std::vector<ScriptedSource> sources = {},
                   SessionOptions options = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const Scenario& scenario() const { return scenario_; }
  const Simulation& sim() const { return *sim_; }
  std::string controller_name() const { return sim_->controller().name(); }
  std::string estimator_name() const { return sim_->estimator().name(); }
  Simulation& sim() { return *sim_; }

  // A new Simulation from s: t = 0, logs restart. Keeps the reference mode, the schedule and the live gains
  // while the scenario keeps its name (an edit of this one); another scenario brings its own.
  void rebuild(const Scenario& s);
  void reset() { rebuild(scenario_); }
  // As if this Session had just been constructed with s and the same sources (nothing carried over): the
  // start of a resimulation (session/timeline.h).
  void restart_fresh(const Scenario& s);

  // The timeline (session/timeline.h, session/input_log.h): the inputs of the run since its last reset, and
  // its record, row k (first_row() … rows() − 1) as TraceWidth(n) numbers and the control step it is of;
  // false if k is out of range (dropped by the cap) or unreadable.
  const InputLog& input_log() const { return log_; }
  void record_input(const Request& r) { log_.record(sim_->steps(), sim_->time(), r); }
  bool read_record(long k, double* values, long* step = nullptr) const;
  long first_row() const { return record_ ? record_->first_row() : 0; }
  // Control steps between two rows of the record at the control period in force (≥ 1).
  int record_stride() const;
  const Record* record() const { return record_.get(); }
  const SessionOptions& options() const { return options_; }
  void set_record_cap_mb(double mb);
  // A row recorded elsewhere (a trace being replayed: session/timeline.h LoadRecord) appended to the record
  // and the history, without stepping.
  void append_record(const double* values);

  // Keyframes: one at every reset and every keyframe_period of simulated time, when every part of the run
  // can be copied (Simulation::snapshot; keyframes_supported() says whether they can).
  std::size_t keyframe_count() const;
  bool keyframes_supported() const { return keyframes_supported_; }
  // The latest keyframe at or before control step `step`, or null.
  const SessionKeyframe* keyframe_before(long step) const;
  // The state of a keyframe (a Session of the same scenario and sources; the record is not touched).
  void restore_keyframe(const SessionKeyframe& k);
  // After a resume's own run reached step k (session/resume.h): this Session takes its state, keeps its
  // record, history, keyframes and inputs before step k and drops the rest (the future is the user's).
  void adopt(Session& resumed);

  // Resume from row `row` of the record (session/resume.h): in the background (the loop polls
  // poll_resume() each frame; a frame never waits for it) or to completion now. While a resume runs, the
  // run does not advance and requests wait.
  std::string begin_resume(long row, bool background);
  bool resuming() const { return resume_ != nullptr; }
  ResumeProgress resume_progress() const;
  void cancel_resume();
  // "" while nothing finished; the message of a resume that finished (or was cancelled) since.
  std::string poll_resume();

  // One control step (scheduled failures fire first). False if the run has diverged.
  bool step();
  // Steps until sim_seconds more have been simulated (carrying the remainder to the next call), or until
  // budget_s of wall time is spent, in which case the backlog is dropped: the run goes slower, not later.
  AdvanceResult advance(double sim_seconds, double budget_s);

  // Joint i (0-based) failed (any mode), and its mode, counting requests not yet applied by a step.
  bool joint_failed(int joint) const;
  std::optional<FailureMode> joint_fault(int joint) const;
  // Fail joint i with spec's mode and parameters (from the next control step; Simulation::set_joint_failure)
  // or repair it. "" or why not (an impossible parameter).
  std::string set_joint_failed(int joint, bool failed, const FailureSpec& spec = {});
  std::string toggle_joint(int joint, const FailureSpec& spec = {}) {
    return set_joint_failed(joint, !joint_failed(joint), spec);
  }
  std::vector<ScheduledFailure>& schedule() { return schedule_; }
  const std::vector<ScheduledFailure>& schedule() const { return schedule_; }

  // Live gains: reach the controller now (so its next compute() uses them) and after every rebuild.
  // Checked by CheckGains (sim/controller_gains.h), the one validator of gains: returns "" when applied,
  // else why not (the gains in force stay): CheckGains' message, or that the controller has no gains.
  std::string set_gains(const ControllerGains& g);
  // Live control period [s]: from the next control step on and after every rebuild of this scenario, through
  // Simulation::set_control_period (snapped to a whole number of plant steps; <= 0: every plant step). An
  // edit of the scenario's own control period replaces it. Ignored when !gains_supported() (it sits in the
  // gains panel).
  void set_control_period(double period);
  // The control period in force [s]: the scenario's, or the live one.
  double control_dt() const;
  // The gains in force as the user set them (the serpenoid's α unfaded, see below).
  ControllerGains gains() const;
  const ControllerGains& built_gains() const { return built_gains_; }  // the controller's at build
  bool gains_supported() const { return gains_supported_; }            // false for controllers without gains

  // A sane stop (operator mode only): the serpenoid term of the controller (α of eq. 14) fades with the
  // commanded speed, α·min(1, |u| / kSerpenoidFullSpeed), low-passed with kSerpenoidFadeTime, so that a
  // robot told to stop (X, O to an idle operator, a target reached) comes to rest instead of undulating on
  // the spot and folding through itself. Scripted references (the paper's cases) keep the full α. A choice
  // of this app, not of the paper; off with set_serpenoid_fade(false).
  static constexpr double kSerpenoidFullSpeed = 0.02;  // [m/s]
  static constexpr double kSerpenoidFadeTime = 1.;     // [s]
  void set_serpenoid_fade(bool on) { fade_on_stop_ = on; }
  double serpenoid_fade() const { return serpenoid_fade_; }  // the factor on α now (1: none)

  // The drag (sim/perturbation.h; Box2D plant only) from the next step on; nullopt lets go. "" or why the
  // plant refuses it (the model plant: always). A reset or a rebuild lets go.
  std::string set_drag(const std::optional<Perturbation>& p);
  const std::optional<Perturbation>& drag() const { return drag_; }
  // The grabbed point in the world now [m] (the drag's line runs from it to the target), if dragging.
  std::optional<Eigen::Vector2d> drag_point() const;

  // The world's obstacles from now on (the obstacle tool, session/requests.h AddObstacle …): the scenario's
  // world.obstacles and the running plant's static bodies. "" or why not (the model plant has no contacts;
  // a bad shape, sim/world.h ValidateWorld); then nothing changes.
  std::string set_obstacles(const std::vector<Obstacle>& obstacles);
  // Joint stops |φ_i| ≤ limit (plant.box2d.joint_limits, joint_limit) from now on: the scenario's keys and
  // the running plant's joints. "" or why not (the model plant has no stops; limit must be in (0, π]).
  std::string set_joint_limits(bool on, double limit);

  ReferenceMode reference_mode() const { return mode_; }
  int scripted_source() const { return source_; }
  const std::vector<ScriptedSource>& sources() const { return sources_; }
  // Switch to the operator reference, restarted at the head's pose now, with command cmd.
  void use_operator(const OperatorCommand& cmd);
  // The operator's command (kept across rebuilds); a steering target (operator mode only).
  void set_operator_command(const OperatorCommand& cmd);
  const OperatorCommand& operator_command() const { return op_cmd_; }
  // Switch to scripted reference `source`, restarted (anchored) at the head's pose now.
  void use_scripted(int source);
  OperatorReference* operator_reference() { return op_; }
  const OperatorReference* operator_reference() const { return op_; }
  // w^r over [t, t + horizon] (the reference ahead), from a copy: the live reference is not advanced.
  std::vector<Eigen::Vector3d> preview(double horizon, int samples) const;

  Eigen::Vector3d head_pose() const;  // [x_h, y_h, θ_1]
  const History& history() const { return history_; }
  // The fault detector's declarations so far (session/diagnosis_events.h; empty unless diagnosis.detector is
  // residual).
  const std::vector<DiagnosisEvent>& diagnosis_events() const { return diagnosis_events_.events(); }
  // Samples the live history keeps (History::capacity; tests make it small to reach its end quickly).
  void set_history_capacity(std::size_t samples) { history_.capacity = samples; }
  long rows() const { return record_ ? record_->rows() : 0; }
  Metrics metrics() const { return metrics_.finish(*sim_); }
  // Simulated time since the run's last export (or its start) [s]: what quitting would lose.
  double unsaved_seconds() const { return std::max(0., sim_->time() - exported_t_); }
  // Writes DIR/trace.csv and DIR/metrics.json of the session so far (the formats of `snakesim run`).
  // Returns "" or an error message.
  std::string export_to(const std::string& dir, std::string* trace_path = nullptr,
                        std::string* metrics_path = nullptr);
  // The same with the trace options of `snakesim run` (--trace-format, --trace-every, --trace none).
  using ExportOptions = TraceExportOptions;
  std::string export_to(const std::string& dir, const ExportOptions& options,
                        std::string* trace_path = nullptr, std::string* metrics_path = nullptr);

 private:
  void install_scripted(int source, bool anchored);
  void fire_schedule();
  void take_keyframe();
  void record_row(const TraceRow& row);

  Scenario scenario_;
  std::vector<ScriptedSource> offered_;  // every reference given to the constructor
  std::vector<ScriptedSource> sources_;  // this scenario's, then offered_ but the one from its file
  std::unique_ptr<Simulation> sim_;
  ReferenceMode mode_ = ReferenceMode::kScripted;
  int source_ = 0;
  OperatorReference* op_ = nullptr;  // owned by sim_ in operator mode
  OperatorCommand op_cmd_;
  std::function<std::unique_ptr<Reference>()> make_scripted_;  // a fresh copy, for the preview
  std::vector<int> pending_;               // −1, or the failed state requested since the last step
  std::vector<FailureMode> pending_mode_;  // its mode
  std::vector<ScheduledFailure> schedule_;
  std::optional<ControllerGains> live_gains_;
  std::optional<double> live_period_;  // [s], as the Simulation snapped it
  ControllerGains built_gains_;
  bool gains_supported_ = false;
  double carry_ = 0.;
  void update_serpenoid_fade();
  bool fade_on_stop_ = true;
  double serpenoid_fade_ = 1., applied_fade_ = 1.;
  History history_;
  DiagnosisEvents diagnosis_events_;
  MetricsAccumulator metrics_;
  SessionOptions options_;
  std::unique_ptr<Record> record_;                                 // null with options_.record false
  double next_record_t_ = -1e300;                                  // a row is kept when t reaches it
  std::vector<double> row_values_;                                 // one row's numbers (TraceValues)
  std::vector<std::shared_ptr<const SessionKeyframe>> keyframes_;  // by step
  double next_keyframe_t_ = 0.;
  bool keyframes_supported_ = false;
  std::unique_ptr<ResumeJob> resume_;
  InputLog log_;
  std::optional<Perturbation> drag_;
  double exported_t_ = 0.;  // sim time of the last export of this run
};

}  // namespace snakesim
