#pragma once
// A scenario: everything one run needs, as plain data. Files under assets/scenarios/ describe scenarios
// (io/scenario_file.h reads them); the app, the batch runner, the benchmarks and the tests all build their
// runs from this struct through Simulation (sim/simulation.h) and the Make* builders (sim/factories.h), so
// they run the same thing.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sim/controller_gains.h"
#include "sim/cost_descent_adaptive_controller.h"
#include "sim/diagnosis_options.h"
#include "sim/ekf.h"
#include "sim/enum_table.h"
#include "sim/failures.h"
#include "sim/gain_schedule.h"
#include "sim/gait_controller.h"
#include "sim/los_path_following.h"
#include "sim/plant.h"
#include "sim/pseudo_diff_estimator.h"
#include "sim/robot.h"

namespace snakesim {

enum class InitialShape {
  kStraight,        // φ = 0
  kSerpenoid,       // φ_i(0) = (2πT/n) α sin(−2πT i/n): eq. 14 integrated, at t = 0
  kSerpenoidPlain,  // φ_i(0) = α sin(−2πT i/n)
  kExplicit,        // φ given
};
const EnumTable<InitialShape>& InitialShapes();  // "straight", "serpenoid", "serpenoid_plain", "explicit"
const char* ToString(InitialShape s);

struct InitialState {
  double x_h = 0., y_h = 0.;  // head position [m]
  double theta_1 = 0.;        // head link heading, project convention (model.md) [rad]
  InitialShape shape = InitialShape::kStraight;
  Eigen::VectorXd phi;  // kExplicit: n−1 joint angles
};

// kGait: sim/gait_controller.h; kCostDescent: the paper's (sim/cost_descent_controller.h);
// kLosPathFollowing: the LOS baseline (sim/los_path_following.h); kCostDescentAdaptive: the failure-aware
// variant (sim/cost_descent_adaptive_controller.h). Every type but the gait reads controller.gains and
// controller.serpenoid (the LOS controller uses only their serpenoid and torque_limit), so that one scenario
// file runs under each of them (`table --set controller.type=...`).
enum class ControllerKind { kGait, kCostDescent, kLosPathFollowing, kCostDescentAdaptive };
const EnumTable<ControllerKind>& ControllerKinds();  // the scenario file's names, in this order
const char* ToString(ControllerKind k);

// The head reference w^r(t) (sim/reference.h, sim/references.h, sim/operator_reference.h).
enum class ReferenceKind { kStraight, kRightTurn, kSine, kSineSec6, kCircle, kOperator };
const EnumTable<ReferenceKind>& ReferenceKinds();  // "straight", "right_turn", "sine", "sine_sec6", …
const char* ToString(ReferenceKind k);

struct ReferenceSpec {
  ReferenceKind kind = ReferenceKind::kStraight;
  // Start of the path; NaN: the initial head position (the head starts on the reference, paper Sec. V).
  Eigen::Vector2d origin = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  // straight, circle, operator: initial heading [rad]; NaN: the initial θ_1.
  double heading = std::numeric_limits<double>::quiet_NaN();
  double speed = 0.1;      // straight, circle, operator, right_turn (eq. 16: 0.1) [m/s]
  double turn_time = 50.;  // right_turn: time of the turn (eq. 16: 50 s) [s]
  double vx = 0.05;        // sine: v_x of eq. 17 (0.05); sine_sec6: v_x of eq. 21 (the paper: 0.15) [m/s]
  double L = std::numeric_limits<double>::quiet_NaN();  // sine_sec6 amplitude [m]; NaN: 2nl (eq. 21)
  double b = std::numeric_limits<double>::quiet_NaN();  // sine_sec6 [rad/s]; NaN: v_x / 3 (eq. 21)
  double radius = 1.;                                   // circle [m]
  int direction = 1;                                    // circle: +1 left (counter-clockwise), −1 right
  double turn_rate = 0.;                                // operator: initial turn-rate command ω [rad/s]
};

// What the controller sees: the true state (kTruth), the EKF's estimate from noisy q (kEkf, paper Sec. V) or
// the measured q with a pseudo-differentiated q̇ (kPseudoDiff, paper Sec. VI).
enum class EstimatorKind { kTruth, kEkf, kPseudoDiff };
const EnumTable<EstimatorKind>&
EstimatorKinds();  // "truth", "ekf", "pseudo_diff" (the scenario file's names)
const char* ToString(EstimatorKind k);

// Noise of the world and the sensors (paper Sec. V: σ_τ = 1e-3 N m, σ_y = 1e-2 m or rad), independent of the
// estimator: the plant receives τ + w, w ~ N(0, torque_sigma² I) drawn once per control step and held over
// its plant steps (failed joints get none, they stay passive); the sensors report q + v, v ~ N(0,
// measurement_sigma² I). A truth estimator ignores the measurement, so with it only the torque noise acts.
// Zero (the default): no noise. Both streams come from one generator seeded with Scenario::seed.
struct NoiseSpec {
  double torque_sigma = 0.;       // [N m]
  double measurement_sigma = 0.;  // [m] on x_h, y_h, [rad] on θ_1, φ_i
};

struct Scenario {
  std::string name = "default";
  std::string description;
  std::string source;  // file it came from, for messages

  RobotParams robot;
  FrictionParams plant_friction;       // the world the robot is in
  FrictionParams controller_friction;  // what the controller's (and estimator's) model assumes (Case 3)
  PlantOptions plant;
  double duration = 20.;       // [s]
  double control_period = 0.;  // [s]; 0 means the plant step
  InitialState initial;
  ControllerKind controller = ControllerKind::kGait;
  GaitOptions gait;       // kGait
  ControllerGains gains;  // kCostDescent, kCostDescentAdaptive (paper eqs. 9, 14, 15); serpenoid for LOS too
  GainSchedule
      schedule;    // controller.schedule: gains per failed set (sim/gain_schedule.h); cost-descent ones
  LosOptions los;  // kLosPathFollowing (its α, ω, δ come from gains.serpenoid: MakeController)
  AdaptiveOptions adaptive;  // kCostDescentAdaptive
  ReferenceSpec reference;
  std::vector<FailureSpec> failures;  // sim/failures.h
  EstimatorKind estimator = EstimatorKind::kTruth;
  EkfOptions ekf;                 // kEkf; the filter's model uses controller_friction
  PseudoDiffOptions pseudo_diff;  // kPseudoDiff
  NoiseSpec noise;
  DiagnosisOptions diagnosis;  // who tells the controller that a joint failed (sim/diagnosis_options.h)
  unsigned seed = 1;
  // Figures the paper reports for this case (metric name → value), shown beside the measured ones.
  std::vector<std::pair<std::string, double>> paper;

  double control_dt() const { return control_period > 0. ? control_period : plant.dt; }
  // The paper's figure for a metric, NaN if it reports none.
  double paper_figure(const std::string& key) const {
    for (const auto& [k, v] : paper)
      if (k == key) return v;
    return std::numeric_limits<double>::quiet_NaN();
  }
  // The serpenoid of the chosen controller (also used for the serpenoid initial shapes).
  const SerpenoidParams& serpenoid() const {
    return controller == ControllerKind::kGait ? gait.serpenoid : gains.serpenoid;
  }
};

// q(0) of the scenario (q̇(0) = 0). A joint locked from t = 0 at a given `angle` starts at that angle.
State InitialStateOf(const Scenario& s);

// Bounds on the robot that keep both plants meaningful: Box2D holds bodies in float and asserts on a
// non-finite position, and on a non-positive inertia about the centre of mass once com_offset moves it.
constexpr double kMaxLinkLength = 10.;     // 2l [m]
constexpr double kMaxLinkMass = 1e4;       // m [kg]
constexpr double kMinInertiaRatio = 1e-5;  // J >= this × m l² (a uniform rod: 1/3)

// Checks a scenario's values for consistency; returns "" or a message naming the offending field.
std::string ValidateScenario(const Scenario& s);

// The control period's one validator (the scenario file and ValidateScenario): "" when period is <= 0 (the
// plant step) or a whole multiple of plant_dt (to rounding, 1e-9 relative), else a message naming
// controller.period.
std::string ValidateControlPeriod(double period, double plant_dt);
// Plant steps per control step for a period [s]: the nearest whole number, at least 1; period <= 0 (or
// NaN) means 1. A live change (the gains panel, a script's `gain period`) snaps through this.
int ControlSubsteps(double period, double plant_dt);

}  // namespace snakesim
