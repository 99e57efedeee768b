#include "sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace snakesim {

const EnumTable<EstimatorKind>& EstimatorKinds() {
  static const EnumTable<EstimatorKind> table = {
      {EstimatorKind::kTruth, "truth", "the controller sees the true state"},
      {EstimatorKind::kEkf, "ekf", "the extended Kalman filter of paper Sec. V, from the measured q"},
      {EstimatorKind::kPseudoDiff, "pseudo_diff", "measured q, q̇ by the pseudo-differentiator of Sec. VI"},
  };
  return table;
}

const EnumTable<ControllerKind>& ControllerKinds() {
  static const EnumTable<ControllerKind> table = {
      {ControllerKind::kGait, "gait", "a PD serpenoid gait, no head tracking"},
      {ControllerKind::kCostDescent, "cost_descent", "the paper's controller (eqs. 7, 9, 13)"},
      {ControllerKind::kLosPathFollowing, "los_path_following", "the LOS path-following baseline"},
      {ControllerKind::kCostDescentAdaptive, "cost_descent_adaptive", "the failure-aware cost descent"},
  };
  return table;
}

const EnumTable<ReferenceKind>& ReferenceKinds() {
  static const EnumTable<ReferenceKind> table = {
      {ReferenceKind::kStraight, "straight", "a straight line at reference.speed"},
      {ReferenceKind::kRightTurn, "right_turn", "two straight lines with a right turn (eq. 16)"},
      {ReferenceKind::kSine, "sine", "the sine curve of eq. 17"},
      {ReferenceKind::kSineSec6, "sine_sec6", "Section VI's sine curve (eq. 21)"},
      {ReferenceKind::kCircle, "circle", "a circle of reference.radius"},
      {ReferenceKind::kOperator, "operator", "the operator's speed and turn-rate commands"},
  };
  return table;
}

const EnumTable<InitialShape>& InitialShapes() {
  static const EnumTable<InitialShape> table = {
      {InitialShape::kStraight, "straight", "φ = 0"},
      {InitialShape::kSerpenoid, "serpenoid", "eq. 14 integrated at t = 0"},
      {InitialShape::kSerpenoidPlain, "serpenoid_plain", "φ_i = α sin(−2πT i/n)"},
      {InitialShape::kExplicit, "explicit", "initial.phi"},
  };
  return table;
}

const char* ToString(EstimatorKind k) { return NameOf(EstimatorKinds(), k); }
const char* ToString(ControllerKind k) { return NameOf(ControllerKinds(), k); }
const char* ToString(ReferenceKind k) { return NameOf(ReferenceKinds(), k); }
const char* ToString(InitialShape s) { return NameOf(InitialShapes(), s); }

State InitialStateOf(const Scenario& s) {
  const int n = s.robot.n;
  State x(n);
  x.q(0) = s.initial.x_h;
  x.q(1) = s.initial.y_h;
  x.q(2) = s.initial.theta_1;
  const SerpenoidParams& sp = s.serpenoid();
  for (int i = 1; i < n; ++i) {
    switch (s.initial.shape) {
      case InitialShape::kStraight:
        x.q(2 + i) = 0.;
        break;
      case InitialShape::kSerpenoid:
        x.q(2 + i) = SerpenoidAngle(sp, n, i, 0., SerpenoidRate::kPaperEq14);
        break;
      case InitialShape::kSerpenoidPlain:
        x.q(2 + i) = SerpenoidAngle(sp, n, i, 0., SerpenoidRate::kAngleDerivative);
        break;
      case InitialShape::kExplicit:
        x.q(2 + i) = s.initial.phi(i - 1);
        break;
    }
  }
  for (const FailureSpec& f : s.failures)
    if (f.mode == FailureMode::kLocked && !std::isnan(f.angle) && f.at == 0. && f.joint >= 0 &&
        f.joint < n - 1)
      x.q(3 + f.joint) = f.angle;
  return x;
}

std::string ValidateControlPeriod(double period, double plant_dt) {
  if (period <= 0.) return "";  // the plant step
  const double ratio = period / plant_dt;
  if (std::round(ratio) >= 1. && std::abs(ratio - std::round(ratio)) <= 1e-9 * ratio) return "";
  std::ostringstream m;  // not std::to_string, which shows 1e-7 as 0.000000
  m << "controller.period = " << period << ": must be a whole multiple of plant.dt = " << plant_dt;
  return m.str();
}

int ControlSubsteps(double period, double plant_dt) {
  if (!(period > 0.)) return 1;
  // Capped so that a huge period (a script's typo) cannot overflow the int.
  return static_cast<int>(std::clamp(std::round(period / plant_dt), 1., 1e9));
}

namespace {

// The robot's parameters, the plant and its world (ValidateScenario's first part).
std::string ValidateRobotAndPlant(const Scenario& s) {
  std::ostringstream e;
  const RobotParams& r = s.robot;
  if (r.n < 2)
    e << "robot.n = " << r.n << ": need at least 2 links";
  else if (r.n > 1000)
    e << "robot.n = " << r.n << ": at most 1000 links";
  else if (!(r.l > 0.) || 2. * r.l > kMaxLinkLength)
    e << "robot.link_length = " << 2. * r.l << ": must be > 0 and <= " << kMaxLinkLength;
  else if (!(r.m > 0.) || r.m > kMaxLinkMass)
    e << "robot.mass = " << r.m << ": must be > 0 and <= " << kMaxLinkMass;
  else if (!(r.J >= kMinInertiaRatio * r.m * r.l * r.l) || !std::isfinite(r.J))
    e << "robot.inertia = " << r.J << ": must be >= " << kMinInertiaRatio
      << " m (link_length / 2)^2 = " << kMinInertiaRatio * r.m * r.l * r.l;
  else if (!(std::abs(r.com_offset) < r.l))
    e << "robot.com_offset = " << r.com_offset << ": must lie within the link (|com_offset| < " << r.l << ")";
  else if (!(s.plant.dt > 0.))
    e << "plant.dt = " << s.plant.dt << ": must be > 0";
  else if (!(s.duration >= 0.))
    e << "duration = " << s.duration << ": must be >= 0";
  else if (const std::string pe = ValidateControlPeriod(s.control_period, s.plant.dt); !pe.empty())
    e << pe;
  else if (s.initial.shape == InitialShape::kExplicit && s.initial.phi.size() != r.n - 1)
    e << "initial.phi has " << s.initial.phi.size() << " entries: need n - 1 = " << r.n - 1;
  else if (s.plant.actuation == Actuation::kServo && s.plant.type != PlantType::kBox2d)
    e << "plant.actuation = servo: only the box2d plant has servo motors";
  else if (!s.plant.world.obstacles.empty() && s.plant.type != PlantType::kBox2d)
    e << "world.obstacles: " << s.plant.world.obstacles.size()
      << " obstacle(s) need plant.type = box2d (the model plant has no contacts)";
  else if (const std::string we = ValidateWorld(s.plant.world); !we.empty())
    e << we;
  else if (!(s.plant.box2d.link_width > 0. && s.plant.box2d.link_width <= kMaxLinkLength))
    e << "plant.box2d.link_width = " << s.plant.box2d.link_width << ": must be in (0, " << kMaxLinkLength
      << "]";
  return e.str();
}

// The controller's gains and the reference's parameters.
std::string ValidateControlAndReference(const Scenario& s) {
  std::ostringstream e;
  const int n = s.robot.n;
  const ReferenceSpec& rf = s.reference;
  const ControllerGains& g = s.gains;
  if (const std::string ge = s.controller != ControllerKind::kGait ? CheckGains(g, n) : ""; !ge.empty())
    e << ge;
  else if (!(g.torque_limit > 0.))
    e << "controller.gains.torque_limit = " << g.torque_limit << ": must be > 0";
  else if ((rf.kind == ReferenceKind::kSine || rf.kind == ReferenceKind::kSineSec6) && !(rf.vx > 0.))
    e << "reference.vx = " << rf.vx << ": must be > 0";
  else if (rf.kind == ReferenceKind::kCircle && !(rf.radius > 0.))
    e << "reference.radius = " << rf.radius << ": must be > 0";
  return e.str();
}

// The noise and the estimator's options.
std::string ValidateNoiseAndEstimator(const Scenario& s) {
  std::ostringstream e;
  const NoiseSpec& nz = s.noise;
  if (!(nz.torque_sigma >= 0.) || !std::isfinite(nz.torque_sigma))
    e << "noise.torque_sigma = " << nz.torque_sigma << ": must be >= 0";
  else if (!(nz.measurement_sigma >= 0.) || !std::isfinite(nz.measurement_sigma))
    e << "noise.measurement_sigma = " << nz.measurement_sigma << ": must be >= 0";
  else if (s.estimator == EstimatorKind::kEkf) {
    const EkfOptions& k = s.ekf;
    // R = σ_y² I must be invertible and P₀ positive definite; the process noise may be 0.
    for (const auto& [key, v] : {std::pair<const char*, double>{"sigma_meas", k.sigma_meas},
                                 {"initial_std_pos", k.initial_std_pos},
                                 {"initial_std_angle", k.initial_std_angle},
                                 {"initial_std_vel", k.initial_std_vel},
                                 {"initial_std_rate", k.initial_std_rate},
                                 {"max_substep", k.max_substep}})
      if (e.str().empty() && !(v > 0. && std::isfinite(v)))
        e << "estimator." << key << " = " << v << ": must be > 0";
    for (const auto& [key, v] : {std::pair<const char*, double>{"sigma_tau", k.sigma_tau},
                                 {"process_noise_pos", k.process_noise_pos},
                                 {"process_noise_angle", k.process_noise_angle},
                                 {"process_noise_vel", k.process_noise_vel},
                                 {"process_noise_rate", k.process_noise_rate}})
      if (e.str().empty() && !(v >= 0. && std::isfinite(v)))
        e << "estimator." << key << " = " << v << ": must be >= 0";
  } else if (s.estimator == EstimatorKind::kPseudoDiff) {
    const double fc = s.pseudo_diff.cutoff_hz;
    if (!(fc > 0. && std::isfinite(fc))) e << "estimator.cutoff_hz = " << fc << ": must be > 0";
  }
  return e.str();
}

// The diagnosis block (sim/diagnosis_options.h).
std::string ValidateDiagnosisOptions(const Scenario& s) {
  std::ostringstream e;
  const DiagnosisOptions& dg = s.diagnosis;
  if (dg.status_words && dg.detector != DetectorKind::kResidual)
    e << "diagnosis.status_words = true: needs diagnosis.detector = residual (the oracle is told anyway, "
         "none is "
         "never told)";
  else if (dg.detector != DetectorKind::kResidual) {
  } else if (s.estimator != EstimatorKind::kEkf)
    e << "diagnosis.detector = residual: needs estimator.type = ekf (the detector reads the EKF's "
         "innovations)";
  else if (s.ekf.covariance_update != CovarianceUpdate::kStandard)
    e << "diagnosis.detector = residual: needs estimator.covariance_update = standard (sim/diagnosis.h)";
  else if (!(dg.threshold > 0. && std::isfinite(dg.threshold)))
    e << "diagnosis.threshold = " << dg.threshold << ": must be > 0";
  else if (!(dg.dwell >= 0. && std::isfinite(dg.dwell)))
    e << "diagnosis.dwell = " << dg.dwell << ": must be >= 0";
  else if (!(dg.nis_window > 0. && std::isfinite(dg.nis_window)))
    e << "diagnosis.nis_window = " << dg.nis_window << ": must be > 0";
  else if (!(dg.locked_dwell >= 0. && std::isfinite(dg.locked_dwell)))
    e << "diagnosis.locked_dwell = " << dg.locked_dwell << ": must be >= 0";
  else if (!(dg.settle >= 0. && std::isfinite(dg.settle)))
    e << "diagnosis.settle = " << dg.settle << ": must be >= 0";
  return e.str();
}

}  // namespace

std::string ValidateScenario(const Scenario& s) {
  for (std::string (*part)(const Scenario&) : {ValidateRobotAndPlant, ValidateControlAndReference})
    if (std::string e = part(s); !e.empty()) return e;
  if (std::string e = ValidateGainSchedule(s.schedule, s.robot.n); !e.empty()) return e;
  for (const FailureSpec& f : s.failures)
    if (std::string e = ValidateFailure(f, s.robot.n); !e.empty()) return e;
  for (std::string (*part)(const Scenario&) : {ValidateNoiseAndEstimator, ValidateDiagnosisOptions})
    if (std::string e = part(s); !e.empty()) return e;
  return "";
}

}  // namespace snakesim
