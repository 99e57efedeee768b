#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "sim/ekf.h"
#include "sim/energy.h"
#include "sim/factories.h"
#include "sim/snake_model.h"

namespace snakesim {

Simulation::Simulation(const Scenario& scenario) : scenario_(scenario) { reset(); }
Simulation::~Simulation() = default;

struct SimulationSnapshot {
  Scenario scenario;
  std::unique_ptr<PlantSnapshot> plant;
  std::unique_ptr<Controller> controller;
  std::unique_ptr<Reference> reference;
  std::unique_ptr<Estimator> estimator;
  int substeps;
  double t;
  long steps, plant_steps;
  State x;
  Eigen::VectorXd tau_prev;
  JointMask failed;
  std::vector<int> override_;
  // The failures' state (sim/failures.h); the entries a joint's fault points at as indices (FaultIndex).
  std::vector<FailureSpec> override_spec;
  std::vector<int> active, locked_by, frozen_by;
  std::vector<JointFaultNow> now;
  JointConditions conditions, next_conditions;
  KnownFaults known;
  Eigen::VectorXd frozen;
  // The residual detector's state (diagnosis.detector = residual) and what it and the status words declared.
  std::unique_ptr<ResidualDetector> detector;
  JointMask declared, status, by_status;
  JointMask declared_locked;  // declared as locked (else free), at declared_angle
  Eigen::VectorXd declared_angle;
  TraceRow last;
  std::string divergence;
  double kinetic, unexplained, reference_energy;
  std::vector<char> obstacles_present;
  bool timed_obstacles;
  std::mt19937_64 rng;
  std::normal_distribution<double> normal;
};

std::shared_ptr<const SimulationSnapshot> Simulation::snapshot() const {
  auto s = std::make_shared<SimulationSnapshot>();
  s->plant = plant_->snapshot();
  s->controller = controller_->clone();
  s->reference = reference_->clone();
  s->estimator = estimator_->clone();
  if (!s->plant || !s->controller || !s->reference || !s->estimator) return nullptr;
  s->scenario = scenario_;
  s->substeps = substeps_;
  s->t = t_;
  s->steps = steps_;
  s->plant_steps = plant_steps_;
  s->x = x_;
  s->tau_prev = tau_prev_;
  s->failed = failed_;
  s->override_ = override_;
  s->override_spec = override_spec_;
  auto indices = [this](const std::vector<const FailureSpec*>& from, std::vector<int>& to) {
    for (const FailureSpec* f : from) to.push_back(fault_index(f));
  };
  indices(active_, s->active);
  indices(locked_by_, s->locked_by);
  indices(frozen_by_, s->frozen_by);
  s->now = now_;
  s->conditions = conditions_;
  s->next_conditions = next_conditions_;
  s->known = known_;
  s->frozen = frozen_;
  if (detector_) s->detector = std::make_unique<ResidualDetector>(*detector_);
  s->declared = declared_;
  s->declared_locked = declared_locked_;
  s->declared_angle = declared_angle_;
  s->status = status_;
  s->by_status = by_status_;
  s->last = last_;
  s->divergence = divergence_;
  s->kinetic = kinetic_;
  s->unexplained = unexplained_;
  s->reference_energy = reference_energy_;
  s->obstacles_present = obstacles_present_;
  s->timed_obstacles = timed_obstacles_;
  s->rng = rng_;
  s->normal = normal_;
  return s;
}

void Simulation::restore(const SimulationSnapshot& s) {
  scenario_ = s.scenario;
  plant_ = s.plant->restore();
  controller_ = s.controller->clone();
  reference_ = s.reference->clone();
  estimator_ = s.estimator->clone();
  servo_model_ = std::make_unique<SnakeModel>(scenario_.robot, scenario_.controller_friction);
  substeps_ = s.substeps;
  t_ = s.t;
  steps_ = s.steps;
  plant_steps_ = s.plant_steps;
  x_ = s.x;
  tau_prev_ = s.tau_prev;
  failed_ = s.failed;
  override_ = s.override_;
  override_spec_ = s.override_spec;
  auto entries = [this](const std::vector<int>& from, std::vector<const FailureSpec*>& to) {
    to.clear();
    for (int k : from) to.push_back(fault_at(k));
  };
  entries(s.active, active_);
  entries(s.locked_by, locked_by_);
  entries(s.frozen_by, frozen_by_);
  now_ = s.now;
  conditions_ = s.conditions;
  next_conditions_ = s.next_conditions;
  known_ = s.known;
  frozen_ = s.frozen;
  detector_ = s.detector ? std::make_unique<ResidualDetector>(*s.detector) : nullptr;
  declared_ = s.declared;
  declared_locked_ = s.declared_locked;
  declared_angle_ = s.declared_angle;
  status_ = s.status;
  by_status_ = s.by_status;
  last_ = s.last;
  divergence_ = s.divergence;
  kinetic_ = s.kinetic;
  unexplained_ = s.unexplained;
  reference_energy_ = s.reference_energy;
  obstacles_present_ = s.obstacles_present;
  timed_obstacles_ = s.timed_obstacles;
  rng_ = s.rng;
  normal_ = s.normal;
}

// A failure entry as a number a snapshot can hold: −1 none, k ≥ 0 scenario_.failures[k], −2 − j the
// override of joint j; fault_at is its inverse.
int Simulation::fault_index(const FailureSpec* f) const {
  if (!f) return -1;
  const std::vector<FailureSpec>& sf = scenario_.failures;
  if (!sf.empty() && f >= sf.data() && f < sf.data() + sf.size()) return static_cast<int>(f - sf.data());
  return -2 - static_cast<int>(f - override_spec_.data());
}

const FailureSpec* Simulation::fault_at(int k) const {
  if (k == -1) return nullptr;
  return k >= 0 ? &scenario_.failures[static_cast<std::size_t>(k)]
                : &override_spec_[static_cast<std::size_t>(-2 - k)];
}

void Simulation::reset() {
  // A world whose obstacles come and go starts with those present at t = 0.
  timed_obstacles_ = AnyTimedObstacle(scenario_.plant.world.obstacles);
  PlantOptions plant_options = scenario_.plant;
  obstacles_present_.assign(scenario_.plant.world.obstacles.size(), 1);
  if (timed_obstacles_) {
    plant_options.world.obstacles = ActiveObstacles(scenario_.plant.world.obstacles, 0.);
    for (std::size_t k = 0; k < obstacles_present_.size(); ++k)
      obstacles_present_[k] = ObstacleActive(scenario_.plant.world.obstacles[k], 0.);
  }
  plant_ = MakePlant(plant_options, scenario_.robot, scenario_.plant_friction);
  controller_ = MakeController(scenario_);
  reference_ = MakeReference(scenario_);
  estimator_ = MakeEstimator(scenario_);
  servo_model_ = std::make_unique<SnakeModel>(scenario_.robot, scenario_.controller_friction);
  set_control_period(scenario_.control_period);
  t_ = 0.;
  steps_ = 0;
  plant_steps_ = 0;
  x_ = InitialStateOf(scenario_);
  plant_->reset(x_);
  estimator_->reset(x_);
  const int joints = scenario_.robot.n - 1;
  tau_prev_ = Eigen::VectorXd::Zero(joints);
  failed_.assign(joints, false);
  declared_.assign(joints, false);
  declared_locked_.assign(joints, false);
  declared_angle_.setZero(joints);
  status_.assign(joints, false);
  by_status_.assign(joints, false);
  detector_.reset();
  if (scenario_.diagnosis.detector == DetectorKind::kResidual && dynamic_cast<SnakeEkf*>(estimator_.get()))
    detector_ = std::make_unique<ResidualDetector>(scenario_.robot.n, scenario_.diagnosis);
  override_.assign(joints, -1);
  override_spec_.assign(joints, FailureSpec{});
  active_.assign(joints, nullptr);
  now_.assign(joints, JointFaultNow{});
  locked_by_.assign(joints, nullptr);
  frozen_by_.assign(joints, nullptr);
  frozen_.setZero(joints);
  conditions_.clear(joints);
  next_conditions_.clear(joints);
  known_.clear(joints);
  plant_->set_joint_conditions(conditions_);
  divergence_.clear();
  rng_.seed(scenario_.seed);
  normal_.reset();
  last_ = TraceRow{};
  kinetic_ = KineticEnergy(scenario_.robot, x_);
  unexplained_ = 0.;
  reference_energy_ = kinetic_;
  update_failures();
}

void Simulation::set_control_period(double period) {
  substeps_ = ControlSubsteps(period, scenario_.plant.dt);
}

std::string Simulation::set_obstacles(const std::vector<Obstacle>& obstacles) {
  if (!plant_->features().obstacles) return plant_->set_obstacles(obstacles);  // its reason
  WorldSpec w = scenario_.plant.world;
  w.obstacles = obstacles;
  if (std::string err = ValidateWorld(w); !err.empty()) return err;
  std::string err = plant_->set_obstacles(ActiveObstacles(obstacles, t_));
  if (!err.empty()) return err;
  scenario_.plant.world.obstacles = obstacles;
  timed_obstacles_ = AnyTimedObstacle(obstacles);
  obstacles_present_.resize(obstacles.size());
  for (std::size_t k = 0; k < obstacles.size(); ++k) obstacles_present_[k] = ObstacleActive(obstacles[k], t_);
  return "";
}

void Simulation::update_obstacles() {
  const std::vector<Obstacle>& all = scenario_.plant.world.obstacles;
  bool changed = false;
  for (std::size_t k = 0; k < all.size(); ++k)
    changed |= (obstacles_present_[k] != 0) != ObstacleActive(all[k], t_);
  if (!changed) return;
  for (std::size_t k = 0; k < all.size(); ++k) obstacles_present_[k] = ObstacleActive(all[k], t_);
  if (plant_->features().obstacles) plant_->set_obstacles(ActiveObstacles(all, t_));
}

void Simulation::set_joint_failed(int joint, bool failed) {
  if (joint < 0 || joint >= static_cast<int>(override_.size())) return;
  if (!failed) {
    override_[joint] = 0;
    return;
  }
  set_joint_failure(joint, FailureSpec{});
}

std::string Simulation::set_joint_failure(int joint, FailureSpec f) {
  if (joint < 0 || joint >= static_cast<int>(override_.size()))
    return "joint " + std::to_string(joint + 1) + " does not exist (joints are 1.." +
           std::to_string(override_.size()) + ")";
  f.joint = joint;
  f.at = t_;
  if (!(f.until > f.at)) f.until = std::numeric_limits<double>::infinity();
  if (f.mode == FailureMode::kLocked && !std::isnan(f.angle) && f.at == 0.) {
    // A lock at a given angle only at the start (sim/failures.h); the plant is already where it starts.
    f.angle = std::numeric_limits<double>::quiet_NaN();
  }
  if (std::string e = ValidateFailure(f, scenario_.robot.n); !e.empty()) return e;
  override_[joint] = 1;
  override_spec_[joint] = f;
  locked_by_[joint] = frozen_by_[joint] = nullptr;  // a new fault: capture its angle and reading afresh
  return "";
}

std::optional<FailureMode> Simulation::fault_mode(int joint) const {
  if (joint < 0 || joint >= static_cast<int>(active_.size()) || !active_[joint]) return std::nullopt;
  // A released lock is a free joint from its release on (the trace's code, the view's mark, the table).
  const FailureMode m = active_[joint]->mode;
  const bool released = m == FailureMode::kLocked && joint < static_cast<int>(now_.size()) &&
                        now_[joint].actuator == ActuatorState::kFree;
  return released ? FailureMode::kFree : m;
}

void Simulation::update_failures() {
  const int joints = static_cast<int>(failed_.size());
  std::fill(active_.begin(), active_.end(), nullptr);
  for (const FailureSpec& f : scenario_.failures)
    if (f.active_at(t_)) active_[f.joint] = &f;  // the last active entry of a joint holds
  for (int j = 0; j < joints; ++j) {
    if (override_[j] == 0) active_[j] = nullptr;
    if (override_[j] == 1) active_[j] = override_spec_[j].active_at(t_) ? &override_spec_[j] : nullptr;
  }
  JointConditions& c = next_conditions_;  // compared with the plant's below (no allocation once sized)
  c = conditions_;
  for (int j = 0; j < joints; ++j) {
    const FailureSpec* f = active_[j];
    now_[j] = FaultNow(f, t_);
    failed_[j] = f != nullptr;
    const ActuatorState a = now_[j].actuator;
    c.free[j] = a == ActuatorState::kFree;
    c.locked[j] = a == ActuatorState::kLocked;
    if (a == ActuatorState::kLocked && locked_by_[j] != f) {
      // The jam holds the joint where it is now (or at the entry's angle, which the run starts at).
      c.lock_angle(j) = std::isnan(f->angle) ? x_.q(3 + j) : f->angle;
      locked_by_[j] = f;
    }
    if (a != ActuatorState::kLocked) locked_by_[j] = nullptr;
    c.torque_scale(j) = a == ActuatorState::kWeak ? f->torque_scale : 1.;
    c.torque_limit(j) = a == ActuatorState::kWeak ? f->torque_limit : std::numeric_limits<double>::infinity();
  }
  if (c != conditions_) {
    conditions_ = c;
    plant_->set_joint_conditions(conditions_);
  }
  known_faults_at(known_);
}

void Simulation::known_faults_at(KnownFaults& k) const {
  // diagnosis.detector (sim/diagnosis_options.h): the oracle is told at `at`, with the true mode; `none` is
  // never told; `residual` knows what the detector (or a status word) declared: with on_detect cut_power
  // every declared joint free, its angle dropped (the paper's recipe); with adapt a joint declared locked
  // locked at the angle estimated then, its angle still measured.
  const int joints = static_cast<int>(now_.size());
  if (static_cast<int>(k.free.size()) != joints) k.clear(joints);
  if (scenario_.diagnosis.detector != DetectorKind::kOracle) {
    k.clear(joints);
    const bool adapt = scenario_.diagnosis.on_detect == OnDetect::kAdapt;
    for (int j = 0; j < joints; ++j) {
      if (!declared_[j]) continue;
      if (adapt && declared_locked_[j]) {
        k.locked[j] = true;
        k.lock_angle(j) = declared_angle_(j);
      } else {
        k.free[j] = k.sensor_dropped[j] = true;
      }
    }
    return;
  }
  for (int j = 0; j < joints; ++j) {
    const JointFaultNow& f = now_[j];
    k.free[j] = f.actuator == ActuatorState::kFree;
    k.locked[j] = f.actuator == ActuatorState::kLocked;
    k.lock_angle(j) = k.locked[j] ? conditions_.lock_angle(j) : 0.;
    k.torque_scale(j) = 1.;  // a weak joint is not known to be weak
    k.sensor_dropped[j] = f.sensor_lost;
  }
}

void Simulation::measure() {
  Measurement& y = y_;
  y.q = x_.q;
  for (Eigen::Index i = 0; i < y.q.size(); ++i) y.q(i) += gaussian(scenario_.noise.measurement_sigma);
  const int joints = static_cast<int>(now_.size());
  for (int j = 0; j < joints; ++j) {
    const JointFaultNow& f = now_[j];
    if (f.sensor_frozen) {
      if (frozen_by_[j] != active_[j]) {
        frozen_(j) = y.q(3 + j);  // the reading at the failure time, noise and all
        frozen_by_[j] = active_[j];
      }
      y.q(3 + j) = frozen_(j);
    } else {
      frozen_by_[j] = nullptr;
    }
    y.q(3 + j) += f.sensor_bias;
  }
  y.known = known_;
}

std::string Simulation::check_finite(const State& x, const Eigen::VectorXd& tau) const {
  // An exploding state need not overflow: Box2D caps each body's motion per step (2 m, π/2 rad), so a
  // blown-up chain spins at ~π/dt rad/s for ever with finite numbers. Hence a velocity limit that shrinks
  // with the step (more than 1 m or 1 rad per plant step is not being integrated any more) and one on the
  // joints' winding (a healthy |φ_i| stays within a few rad).
  const double v_max = std::min(1e3, 1. / scenario_.plant.dt);
  const int n = x.links();
  const bool fine =
      x.q.allFinite() && x.qd.allFinite() && tau.allFinite() && x.qd.cwiseAbs().maxCoeff() <= v_max &&
      (n <= 1 || x.q.tail(n - 1).cwiseAbs().maxCoeff() <= 100.) && x.q.head(2).cwiseAbs().maxCoeff() <= 1e5;
  if (fine) return "";  // the common case, without building a message (an ostringstream costs ~1 µs)
  std::ostringstream m;
  if (!x.q.allFinite() || !x.qd.allFinite())
    m << "non-finite state";
  else if (!tau.allFinite())
    m << "non-finite torque";
  else if (x.qd.cwiseAbs().maxCoeff() > v_max)
    m << "exploding velocity (|q̇| = " << x.qd.cwiseAbs().maxCoeff() << " > " << v_max << ")";
  else if (n > 1 && x.q.tail(n - 1).cwiseAbs().maxCoeff() > 100.)
    m << "exploding joint angle (|φ| = " << x.q.tail(n - 1).cwiseAbs().maxCoeff() << " rad)";
  else if (x.q.head(2).cwiseAbs().maxCoeff() > 1e5)
    m << "head beyond 100 km";
  else
    return "";
  m << " at t = " << t_ << " s";
  return m.str();
}

std::string Simulation::check_energy(double work) {
  // The unexplained gain U ← λ U + max(0, T₁ − T₀ − max(W, 0)) against the energy scale before the step,
  // T_ref ← max(T₀, λ T_ref), both with λ = kEnergyLeak (U and T_ref forget at the same rate, so a gain in U
  // is always weighed against at least the energy of its own step, decayed alike). Flagged when
  //   U > c T_ref + n m (0.1 m/s)²,   c = kEnergyTolerance = 1.
  // What it catches (T₀ well above the floor): a single kick of the rates by k gains (k² − 1) T₀, flagged
  // at that step for k > √(1 + c) ≈ 1.41; steady growth by g per control step (no torque work) brings U /
  // T_ref to (g² − 1) / (1 − λ / g²), flagged for g > 1.106. c is 1.7× the worst healthy run measured (the
  // paper's right turn at n = 100 on Box2D, 0.60 in its first 0.2 s). The floor keeps starts from rest
  // (T_ref = 0) from tripping it: n = 100 from rest gains more than n m (0.03 m/s)² beyond W in its first
  // step. docs/model.md "Long bodies on Box2D" has the measurements.
  const double before = kinetic_;
  kinetic_ = KineticEnergy(scenario_.robot, x_);
  reference_energy_ = std::max(before, kEnergyLeak * reference_energy_);
  unexplained_ = kEnergyLeak * unexplained_ + std::max(0., kinetic_ - before - std::max(work, 0.));
  const RobotParams& r = scenario_.robot;
  const double bound = kEnergyTolerance * reference_energy_ + r.n * r.m * 0.01;
  if (unexplained_ <= bound) return "";
  std::ostringstream m;
  m << "energy growth no torque explains (kinetic energy " << kinetic_ << " J, " << unexplained_
    << " J gained beyond the torques' work over the last steps, bound " << bound << " J) at t = " << t_
    << " s";
  return m.str();
}

double Simulation::gaussian(double sigma) { return sigma > 0. ? sigma * normal_(rng_) : 0.; }

// The diagnosis between the estimate and the control (issue 23): the actuators' status words, if the scenario
// reads them, then the detector; a joint it declares is switched off and handed over (D7).
void Simulation::diagnose() {
  if (detector_ && scenario_.diagnosis.status_words) {
    for (size_t j = 0; j < declared_.size(); ++j) {  // the words sent over the last control step
      if (status_[j] && !declared_[j]) declared_[j] = by_status_[j] = true;
      if (!status_[j] && by_status_[j])
        declared_[j] = by_status_[j] = declared_locked_[j] = false;  // repaired
    }
  }
  if (detector_) {
    SnakeEkf& ekf = static_cast<SnakeEkf&>(*estimator_);
    const Declaration d = detector_->update(t_, ekf, tau_prev_, declared_);
    if (d) {  // switched off; treated as free (cut_power) or as the mode declared (adapt) from now on
      const auto j = static_cast<size_t>(d.joint);
      declared_[j] = true;
      declared_locked_[j] = d.mode == FailureMode::kLocked;
      ekf.shift_estimate(detector_->handover());  // D7
      xhat_ = ekf.estimate();
      declared_angle_(d.joint) = xhat_.q(3 + d.joint);
    }
    known_faults_at(known_);
  }
}

// The actuator command from the control output: the torques with their noise (one draw per joint and control
// step), and the servo targets of Sec. VI.
void Simulation::actuator_command(const ControlOutput& u, const State& xhat) {
  ActuatorCommand& cmd = cmd_;
  cmd.tau = u.tau;
  // Torque noise, one draw per joint and control step (free joints draw too, so that failing a joint does
  // not shift the other joints' noise, but stay at exactly 0; so does a healthy joint whose power a detector
  // cut).
  for (Eigen::Index i = 0; i < cmd.tau.size(); ++i) {
    const double w = gaussian(scenario_.noise.torque_sigma);
    if (!conditions_.is_free(static_cast<int>(i)) && !cut_off(static_cast<int>(i))) cmd.tau(i) += w;
  }
  if (scenario_.plant.actuation == Actuation::kServo) {
    // Velocity servos (paper Sec. VI): each motor tracks the joint velocity that the controller's model
    // predicts at the end of the control period under τ, φ̇ + T_c φ̈ with q̈ = H⁻¹(Eτ − h) (eq. 3), with at
    // most |τ_i| of torque — so a failed joint (τ_i = 0) stays passive.
    const int nj = static_cast<int>(u.tau.size());
    const Eigen::VectorXd qdd = servo_model_->qdd(xhat.q, xhat.qd, cmd.tau);
    cmd.servo_speed = xhat.qd.tail(nj) + (substeps_ * scenario_.plant.dt) * qdd.tail(nj);
    cmd.servo_max_torque = cmd.tau.cwiseAbs();
  }
}

// The plant's substeps of one control step: applied_ and the contact forces averaged over them; returns a
// drag's work over the step (sim/perturbation.h; plants with external forces), for the energy check.
double Simulation::step_plant() {
  Eigen::VectorXd& applied = applied_;
  applied.setZero(cmd_.tau.size());
  Eigen::VectorXd& contact = last_.contact_force;
  contact.setZero(x_.links());
  const double dt = scenario_.plant.dt;
  double external_work = 0.;
  const bool external = plant_->features().external_forces;
  for (int k = 0; k < substeps_; ++k) {
    plant_->step(cmd_, dt);
    if (external) external_work += plant_->perturbation_work();
    applied += plant_->applied_torque();
    contact += plant_->contact_force();
  }
  applied /= substeps_;
  contact /= substeps_;
  return external_work;
}

// The trace row of [t, t + T_c): state, estimate, reference, torques, the faults and what is known of them,
// the measured joint angles and the diagnosis.
void Simulation::log_row(const RefSample& ref, const State& xhat, const ControlOutput& u,
                         const Measurement& y) {
  const Eigen::VectorXd& applied = applied_;
  last_.t = t_;
  last_.x = x_;
  last_.estimate = xhat;
  last_.ref = ref;
  last_.tau = applied;
  last_.tau_cmd = u.tau;
  last_.V = u.V;
  last_.tau_norm = applied.norm();
  last_.failed = failed_;
  last_.fault.resize(failed_.size());
  last_.y_phi.resize(static_cast<Eigen::Index>(failed_.size()));
  for (std::size_t j = 0; j < failed_.size(); ++j) {
    const std::optional<FailureMode> m = fault_mode(static_cast<int>(j));
    last_.fault[j] = m ? FaultCode(*m) : 0;
    last_.y_phi(static_cast<Eigen::Index>(j)) = now_[j].sensor_lost ? std::numeric_limits<double>::quiet_NaN()
                                                                    : y.q(3 + static_cast<Eigen::Index>(j));
  }
  last_.known.resize(failed_.size());
  last_.known_mode.resize(failed_.size());
  for (std::size_t j = 0; j < failed_.size(); ++j) {
    const int i = static_cast<int>(j);
    last_.known[j] = known_.is_free(i) || known_.is_locked(i);
    last_.known_mode[j] = known_.is_free(i)     ? FaultCode(FailureMode::kFree)
                          : known_.is_locked(i) ? FaultCode(FailureMode::kLocked)
                                                : 0;
    // The mode diagnosed (a lock cut off under cut_power is told free but was diagnosed locked).
    if (detector_ && declared_[j] && declared_locked_[j])
      last_.known_mode[j] = FaultCode(FailureMode::kLocked);
  }
  if (detector_) {
    last_.diagnosis_state = detector_->state();
    last_.hypothesis_p = detector_->probabilities();
    last_.detector_statistic = detector_->statistics().size() ? detector_->statistics().maxCoeff() : 0.;
  } else {
    last_.diagnosis_state =
        CountFailed(last_.known) > 0 ? DiagnosisState::kDeclared : DiagnosisState::kNominal;
  }
}

bool Simulation::step() {
  if (diverged()) return false;
  update_failures();
  if (timed_obstacles_) update_obstacles();
  // reference → estimate → control
  // (Every vector below is a member, sized by the first step: a step allocates nothing after it.)
  const RefSample ref = reference_->sample(t_);
  measure();
  const Measurement& y = y_;
  xhat_ = estimator_->update(t_, tau_prev_, y, x_);
  diagnose();
  const State& xhat = xhat_;
  divergence_ = estimator_->failure();
  if (divergence_.empty() && (!xhat.q.allFinite() || !xhat.qd.allFinite()))
    divergence_ = "non-finite estimate from the " + estimator_->name() + " estimator";
  if (!divergence_.empty()) {
    std::ostringstream m;
    m << divergence_ << " at t = " << t_ << " s";
    divergence_ = m.str();
    return false;
  }
  u_ = controller_->compute(t_, xhat, ref, known_);
  ControlOutput& u = u_;
  for (int i = 0; i < static_cast<int>(u.tau.size()); ++i)
    if (known_.is_free(i) || known_.is_locked(i))
      u.tau(i) = 0.;  // not commanded, whatever the controller says
  divergence_ = check_finite(x_, u.tau);
  if (!divergence_.empty()) return false;
  // plant
  actuator_command(u, xhat);
  const double external_work = step_plant();
  const Eigen::VectorXd& applied = applied_;
  const double dt = scenario_.plant.dt;
  log_row(ref, xhat, u, y);
  status_ = conditions_.free;  // what each actuator's status word says about this control step (free: off)
  // measure
  plant_->state_into(x_);
  tau_prev_ = u.tau;
  ++steps_;
  plant_steps_ += substeps_;
  t_ = plant_steps_ * dt;  // counted, not summed, so that times are exact multiples of the plant step
  divergence_ = check_finite(x_, applied);
  if (divergence_.empty())
    divergence_ = check_energy(TorqueWork(applied, last_.x, x_, substeps_ * dt) + external_work);
  return true;
}

}  // namespace snakesim
