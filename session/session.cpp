#include "session/session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "io/atomic_file.h"
#include "io/metrics_json.h"
#include "io/scenario_json.h"
#include "io/trace_csv.h"
#include "session/anchored_reference.h"
#include "session/resume.h"
#include "session/scenario_snapshot.h"
#include "session/scene.h"
#include "session/timeline.h"
#include "sim/factories.h"

namespace snakesim {

namespace {

// Whether a and b were loaded from the same file (by name when either has no file).
bool SameFile(const Scenario& a, const Scenario& b) {
  if (a.source.empty() || b.source.empty()) return a.name == b.name;
  std::error_code ea, eb;
  const auto pa = std::filesystem::weakly_canonical(a.source, ea);
  const auto pb = std::filesystem::weakly_canonical(b.source, eb);
  return ea || eb ? a.source == b.source : pa == pb;
}

}  // namespace

Session::Session(const Scenario& scenario, std::vector<ScriptedSource> sources, SessionOptions options)
    : offered_(std::move(sources)), options_(std::move(options)) {
  if (options_.record)
    record_ = std::make_unique<Record>(TraceWidth(scenario.robot.n), options_.record_root,
                                       1e6 * options_.record_cap_mb);
  rebuild(scenario);
}

Session::~Session() = default;  // a running resume is stopped and joined by ResumeJob's destructor

void Session::set_record_cap_mb(double mb) {
  options_.record_cap_mb = mb;
  if (record_) record_->set_cap_bytes(1e6 * mb);
}

void Session::rebuild(const Scenario& s) {
  if (sim_ && s.name != scenario_.name) {
    // Another scenario brings its own gains, reference and failures.
    live_gains_.reset();
    live_period_.reset();
    mode_ = ReferenceMode::kScripted;
    source_ = 0;
    schedule_.clear();
  }
  // A control period edited in the scenario section replaces a live one (the newer choice wins).
  if (sim_ && s.control_period != scenario_.control_period) live_period_.reset();
  scenario_ = s;
  sources_.assign(1, {"this scenario's reference", s});
  for (const ScriptedSource& o : offered_)
    if (!SameFile(o.scenario, s)) sources_.push_back(o);
  if (source_ >= static_cast<int>(sources_.size())) source_ = 0;
  sim_ = std::make_unique<Simulation>(scenario_);
  drag_.reset();  // the new plant holds none
  op_ = nullptr;
  const int joints = scenario_.robot.n - 1;
  pending_.assign(joints, -1);
  pending_mode_.assign(joints, FailureMode::kFree);
  for (ScheduledFailure& f : schedule_) f.done = false;
  schedule_.erase(std::remove_if(schedule_.begin(), schedule_.end(),
                                 [joints](const ScheduledFailure& f) { return f.joint >= joints; }),
                  schedule_.end());
  // Does the controller take gains? Those without (the gait) say so.
  const std::optional<ControllerGains> built = sim_->controller().gains();
  gains_supported_ = built.has_value();
  built_gains_ = built.value_or(ControllerGains{});
  if (live_gains_) {
    if (live_gains_->K_phi.size() != joints) live_gains_->K_phi.resize(0);
    sim_->controller().set_gains(*live_gains_);
  }
  if (live_period_) sim_->set_control_period(*live_period_);
  // The reference: the scenario's own at t = 0, or what the user chose, restarted at the initial pose.
  make_scripted_ = [sc = scenario_]() { return MakeReference(sc); };
  if (scenario_.reference.kind == ReferenceKind::kOperator) {
    // The scenario's reference is the operator's (reference.type = operator): steer that one, built here
    // (the same as the Simulation's own) so that the Session knows its type without a dynamic_cast.
    std::unique_ptr<OperatorReference> own = MakeOperatorReference(scenario_);
    op_ = own.get();
    op_cmd_ = own->command();
    sim_->set_reference(std::move(own));
    mode_ = ReferenceMode::kOperator;
  } else if (mode_ == ReferenceMode::kOperator) {
    use_operator(op_cmd_);
  } else if (source_ != 0) {
    install_scripted(source_, true);
  }
  carry_ = 0.;
  serpenoid_fade_ = applied_fade_ = 1.;  // the new controller has the full α
  history_.clear(joints);
  diagnosis_events_.clear(joints);
  metrics_ = MetricsAccumulator{};
  if (record_) record_->clear(TraceWidth(scenario_.robot.n));
  next_record_t_ = -1e300;
  row_values_.assign(TraceWidth(scenario_.robot.n), 0.);
  // The timeline's log restarts with what was carried over, as the requests that give it to a fresh
  // Session in the order rebuild applied it (gains, period, reference, schedule).
  std::vector<Request> carried;
  if (live_gains_) carried.push_back(SetGains{*live_gains_});
  if (live_period_) carried.push_back(SetControlPeriod{*live_period_});
  if (scenario_.reference.kind != ReferenceKind::kOperator) {
    if (mode_ == ReferenceMode::kOperator)
      carried.push_back(UseOperator{op_cmd_});
    else if (source_ != 0)
      carried.push_back(UseScripted{source_});
  }
  for (const ScheduledFailure& f : schedule_)
    carried.push_back(ScheduleFailure{f.joint, f.at, f.fail, f.spec});
  log_.restart(scenario_, std::move(carried));
  keyframes_.clear();
  next_keyframe_t_ = 0.;
  exported_t_ = 0.;
  take_keyframe();
}

std::string Session::set_drag(const std::optional<Perturbation>& p) {
  std::string err = sim_->plant().set_perturbation(p);
  if (err.empty()) drag_ = p;
  return err;
}

std::string Session::set_obstacles(const std::vector<Obstacle>& obstacles) {
  std::string err = sim_->set_obstacles(obstacles);
  if (err.empty()) scenario_.plant.world.obstacles = obstacles;
  return err;
}

std::string Session::set_joint_limits(bool on, double limit) {
  if (!sim_->plant().features().joint_stops) return sim_->plant().set_joint_limits(on, limit);
  if (!(limit > 0. && limit <= M_PI)) return "plant.box2d.joint_limit must be in (0, π] rad";
  if (std::string err = sim_->plant().set_joint_limits(on, limit); !err.empty()) return err;
  scenario_.plant.box2d.joint_limits = on;
  scenario_.plant.box2d.joint_limit = limit;
  return "";
}

std::optional<Eigen::Vector2d> Session::drag_point() const {
  if (!drag_) return std::nullopt;
  const SnakeGeometry g = SnakeGeometryOf(scenario_.robot, sim_->true_state());
  if (drag_->link < 0 || drag_->link >= static_cast<int>(g.links.size())) return std::nullopt;
  const LinkSegment& k = g.links[drag_->link];
  const Eigen::Vector2d e(std::cos(k.theta), std::sin(k.theta)), en(-e.y(), e.x());
  return 0.5 * (k.tail + k.head) + drag_->local.x() * e + drag_->local.y() * en;
}

void Session::restart_fresh(const Scenario& s) {
  sim_.reset();  // rebuild then acts as the constructor's: nothing of the old run carried over
  mode_ = ReferenceMode::kScripted;
  source_ = 0;
  op_ = nullptr;
  op_cmd_ = OperatorCommand{};
  schedule_.clear();
  live_gains_.reset();
  live_period_.reset();
  rebuild(s);
}

void Session::append_record(const double* values) {
  history_.add(TraceRowFromValues(values, scenario_.robot.n));
  if (record_) record_->append(record_->rows(), values);
}

bool Session::read_record(long k, double* values, long* step) const {
  return record_ && record_->read(k, step, values);
}

void Session::record_row(const TraceRow& row) {
  if (!record_ || row.t < next_record_t_ - 1e-12) return;
  next_record_t_ = row.t + options_.record_period;
  // The row's numbers as they are (TraceWidth doubles); export_to formats them as trace.csv. Formatting
  // every step (~80 shortest round-trip decimals) took longer than the n = 10 step itself.
  TraceValues(row, row_values_.data());
  record_->append(sim_->steps() - 1, row_values_.data());
}

void Session::fire_schedule() {
  for (ScheduledFailure& f : schedule_)
    if (!f.done && sim_->time() + 1e-12 >= f.at) {
      set_joint_failed(f.joint, f.fail, f.spec);
      f.done = true;
      f.fired_t = sim_->time();
    }
}

void Session::update_serpenoid_fade() {
  double want = 1.;
  if (fade_on_stop_ && mode_ == ReferenceMode::kOperator && op_)
    want = std::min(1., std::abs(op_->command().speed) / kSerpenoidFullSpeed);
  serpenoid_fade_ += (1. - std::exp(-control_dt() / kSerpenoidFadeTime)) * (want - serpenoid_fade_);
  if (want == 1. && serpenoid_fade_ > 0.999) serpenoid_fade_ = 1.;
  if (!gains_supported_ || serpenoid_fade_ == applied_fade_) return;
  if (serpenoid_fade_ != 1. && std::abs(serpenoid_fade_ - applied_fade_) < 1e-3) return;
  ControllerGains g = live_gains_ ? *live_gains_ : built_gains_;
  g.serpenoid.alpha *= serpenoid_fade_;
  sim_->controller().set_gains(g);  // the controller only: the control period stays
  applied_fade_ = serpenoid_fade_;
}

ControllerGains Session::gains() const {
  ControllerGains g = sim_->controller().gains().value_or(ControllerGains{});
  if (applied_fade_ != 1.) g.serpenoid.alpha = (live_gains_ ? *live_gains_ : built_gains_).serpenoid.alpha;
  return g;
}

bool Session::step() {
  if (sim_->diverged()) return false;
  fire_schedule();
  update_serpenoid_fade();
  if (!sim_->step()) return false;
  std::fill(pending_.begin(), pending_.end(), -1);
  const TraceRow& row = sim_->last_row();
  metrics_.add(row);
  history_.add(row);
  if (scenario_.diagnosis.detector == DetectorKind::kResidual) diagnosis_events_.add(row);
  record_row(row);
  if (sim_->time() >= next_keyframe_t_ - 1e-12) take_keyframe();
  return true;
}

AdvanceResult Session::advance(double sim_seconds, double budget_s) {
  using Clock = std::chrono::steady_clock;
  AdvanceResult r;
  const auto start = Clock::now();
  const double t0 = sim_->time();
  carry_ += sim_seconds;
  while (carry_ > 1e-12) {
    const double before = sim_->time();
    if (!step()) {
      r.diverged = true;
      carry_ = 0.;
      break;
    }
    carry_ -= sim_->time() - before;
    ++r.steps;
    if ((r.steps & 7) == 0 && std::chrono::duration<double>(Clock::now() - start).count() > budget_s) {
      r.limited = carry_ > control_dt();
      carry_ = 0.;
      break;
    }
  }
  r.sim_seconds = sim_->time() - t0;
  r.diverged = r.diverged || sim_->diverged();
  return r;
}

bool Session::joint_failed(int joint) const {
  if (joint < 0 || joint >= static_cast<int>(pending_.size())) return false;
  if (pending_[joint] >= 0) return pending_[joint] == 1;
  const JointMask& m = sim_->failed();
  return joint < static_cast<int>(m.size()) && m[joint];
}

std::optional<FailureMode> Session::joint_fault(int joint) const {
  if (joint < 0 || joint >= static_cast<int>(pending_.size())) return std::nullopt;
  if (pending_[joint] >= 0)
    return pending_[joint] == 1 ? std::optional<FailureMode>(pending_mode_[joint]) : std::nullopt;
  return sim_->fault_mode(joint);
}

std::string Session::set_joint_failed(int joint, bool failed, const FailureSpec& spec) {
  if (joint < 0 || joint >= static_cast<int>(pending_.size())) return "";
  if (failed) {
    if (std::string err = sim_->set_joint_failure(joint, spec); !err.empty()) return err;
  } else {
    sim_->set_joint_failed(joint, false);
  }
  pending_[joint] = failed ? 1 : 0;
  pending_mode_[joint] = spec.mode;
  return "";
}

std::string Session::set_gains(const ControllerGains& g) {
  if (!gains_supported_)
    return "controller.type is '" + controller_name() +
           "', which has no gains (K_w1, K_w2, K_phi, the serpenoid and torque_limit are the cost-descent "
           "controllers')";
  if (std::string e = CheckGains(g, scenario_.robot.n); !e.empty()) return e;
  live_gains_ = g;
  sim_->controller().set_gains(*live_gains_);
  applied_fade_ = 1.;  // full α now; the next step fades it again if the robot is stopped
  return "";
}

void Session::set_control_period(double period) {
  sim_->set_control_period(period);
  live_period_ = sim_->control_period();
}

double Session::control_dt() const { return sim_->control_period(); }

int Session::record_stride() const {
  return std::max(1, static_cast<int>(std::ceil(options_.record_period / control_dt() - 1e-9)));
}

Eigen::Vector3d Session::head_pose() const {
  const State& x = sim_->true_state();
  return Eigen::Vector3d(x.q(0), x.q(1), x.q(2));
}

void Session::use_operator(const OperatorCommand& cmd) {
  op_cmd_ = cmd;
  auto r = std::make_unique<OperatorReference>(head_pose(), sim_->time());
  r->set_command(cmd);
  op_ = r.get();
  sim_->set_reference(std::move(r));
  mode_ = ReferenceMode::kOperator;
}

void Session::use_scripted(int source) {
  if (source < 0 || source >= static_cast<int>(sources_.size())) return;
  install_scripted(source, true);
}

void Session::install_scripted(int source, bool anchored) {
  const Scenario src = sources_[source].scenario;
  const Eigen::Vector3d pose = head_pose();
  const double t = sim_->time();
  if (anchored)
    make_scripted_ = [src, pose, t]() {
      return std::make_unique<AnchoredReference>(MakeReference(src), pose, t);
    };
  else
    make_scripted_ = [src]() { return MakeReference(src); };
  sim_->set_reference(make_scripted_());
  op_ = nullptr;
  mode_ = ReferenceMode::kScripted;
  source_ = source;
}

void Session::set_operator_command(const OperatorCommand& cmd) {
  op_cmd_ = cmd;
  if (op_) op_->set_command(cmd);
}

std::vector<Eigen::Vector3d> Session::preview(double horizon, int samples) const {
  std::vector<Eigen::Vector3d> out;
  if (samples < 2) return out;
  std::unique_ptr<Reference> r;
  if (op_)
    r = std::make_unique<OperatorReference>(*op_);
  else
    r = make_scripted_();
  const double t0 = sim_->time();
  for (int k = 0; k < samples; ++k) out.push_back(r->sample(t0 + horizon * k / (samples - 1)).w);
  return out;
}

std::string Session::export_to(const std::string& dir, std::string* trace_path, std::string* metrics_path) {
  return export_to(dir, ExportOptions{}, trace_path, metrics_path);
}

std::string Session::export_to(const std::string& dir, const ExportOptions& o, std::string* trace_path,
                               std::string* metrics_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return dir + ": cannot create the directory (" + ec.message() + ")";
  const bool trace = o.write_trace && record_ && record_->ok();
  const std::string tp = trace ? (fs::path(dir) / TraceFileName(o.format)).string() : "";
  const std::string mp = (fs::path(dir) / "metrics.json").string();
  // The session as run (session/scenario_snapshot.h): obstacles with the times they came and went, the
  // failures with theirs, the gains and the control period in force; `snakesim replay` draws that world.
  const std::string as_run = ScenarioToJson(SessionScenario(*this)).dump(2);
  try {
    WriteFileAtomically((fs::path(dir) / "scenario.json").string(), as_run + "\n");
    if (trace) {
      TraceMeta meta;
      meta.n = scenario_.robot.n;
      meta.scenario_json = as_run;
      meta.scenario_name = scenario_.name;
      meta.scenario_source = scenario_.source;
      const int every = std::max(1, o.trace_every);
      meta.trace_every = every * record_stride();
      meta.control_dt = control_dt();
      const std::unique_ptr<TraceWriter> out = OpenTraceWriter(o.format, dir, meta);
      std::vector<double> v(row_values_.size());
      for (long k = first_row(); k < rows() && read_record(k, v.data()); ++k)
        if ((k - first_row()) % every == 0) out->row(v.data());
      out->commit();
    }
    WriteFileAtomically(mp, MetricsJson(metrics(), scenario_));
  } catch (const std::exception& e) {
    return e.what();
  }
  if (trace_path) *trace_path = tp;
  if (metrics_path) *metrics_path = mp;
  exported_t_ = sim_->time();
  if (o.write_trace && (!record_ || !record_->ok()))
    return "no trace: " + (record_ ? record_->error() : std::string("this session keeps no record"));
  return "";
}

}  // namespace snakesim
