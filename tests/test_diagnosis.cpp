// The fault detector of sim/diagnosis.h (issue 23): its signatures against a second filter run on the
// hypothesis (the bank-of-filters reading of eqs. D1-D4), detection and isolation of a free joint in the
// closed loop, no alarm on healthy runs of the paper's cases, and the metrics of sim/diagnosis_metrics.h.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/assets.h"
#include "io/scenario_file.h"
#include "sim/diagnosis.h"
#include "sim/ekf.h"
#include "sim/metrics.h"
#include "sim/model_plant.h"
#include "sim/simulation.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Robot;

// D1-D3 against the filter they linearise: two EKFs see the same measurements of a plant whose joint j is
// passive; the nominal one is told the commanded τ_j, the hypothesis one τ_j = 0. The detector follows the
// nominal filter; its δ_j must be the difference of the two filters' means to first order in the fault:
// the remainder, relative to the difference, shrinks in proportion to the fault's size (torque amplitude a,
// then a / 4). Both restart together when the CUSUM does (D5).
double SignatureRemainder(double amplitude) {
  const int n = 10, joints = n - 1, fj = 4;
  const RobotParams rp = Robot(n);
  FrictionParams fr;
  ModelPlant plant(rp, fr);
  SnakeEkf nominal(rp, fr), hypothesis(rp, fr);
  DiagnosisOptions o;
  o.threshold = 1e9;  // never declare: follow δ_j
  ResidualDetector det(n, o);
  State x0(n);
  for (int i = 0; i < joints; ++i) x0.q(3 + i) = 0.4 * std::sin(0.7 * i);
  plant.reset(x0);
  nominal.reset(x0);
  hypothesis.reset(x0);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0., 1e-2);
  Measurement y;
  y.known = KnownFaults{};  // every angle measured
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(joints), tau_h = tau;
  const double T = 1e-3;
  double worst = 0., largest = 0.;
  for (int k = 0; k < 100; ++k) {
    const double t = k * T;
    y.q = plant.state().q;
    for (int i = 0; i < n + 2; ++i) y.q(i) += noise(rng);
    nominal.update(t, tau, y, plant.state());
    hypothesis.update(t, tau_h, y, plant.state());
    det.update(t, nominal, tau, JointMask(joints, false));
    // D5: when g_j falls to 0 the most likely onset is now and δ_j restarts at 0; the hypothesis filter
    // restarts there too (it takes the nominal mean).
    if (det.statistics()(fj) == 0.) hypothesis.shift_estimate(nominal.eta() - hypothesis.eta());
    const Eigen::VectorXd diff = hypothesis.eta() - nominal.eta();
    worst = std::max(worst, (diff - det.signature(fj)).norm());
    largest = std::max(largest, diff.norm());
    // A smooth torque on every joint; joint fj's does not reach the plant.
    for (int i = 0; i < joints; ++i) tau(i) = amplitude * std::sin(3. * t + i);
    tau_h = tau;
    tau_h(fj) = 0.;
    ActuatorCommand cmd;
    cmd.tau = tau_h;
    plant.step(cmd, T);
  }
  std::printf(
      "[ signature ] a = %.4f N m: max |(eta_H - eta_N) - delta| = %.3g, max |eta_H - eta_N| = %.3g\n",
      amplitude, worst, largest);
  EXPECT_GT(largest, 1e-4) << "the fault must move the hypothesis filter";
  return worst / largest;
}

TEST(Diagnosis, SignatureIsTheHypothesisFiltersMeanToFirstOrder) {
  const double r1 = SignatureRemainder(0.004), r2 = SignatureRemainder(0.001);
  EXPECT_LT(r2, 0.05) << "D1-D3 are the hypothesis filter's mean to first order";
  EXPECT_LT(r2, 0.5 * r1) << "the remainder is of second order in the fault";
}

// D8-D10 against the filter they linearise: the plant's joint fj is locked from the start; the hypothesis
// EKF is given, each period, the torque on joint fj that makes its own prior rate φ̇_fj zero, found by a
// finite difference of its prediction (two trial predictions, torque 0 and 1, on copies of it), and its
// joint fj is held at the onset's angle with rate 0 after each correction (the constrained coordinates take
// no gain). Its mean must differ from the nominal one by the detector's δ of "joint fj locked", to first
// order: the remainder, relative to the difference, shrinks with the difference's size (the torques and the
// measurement noise scaled down together by 4).
double LockedSignatureRemainder(double amplitude, double sigma) {
  const int n = 10, joints = n - 1, fj = 4, h_lock = joints + fj;
  const RobotParams rp = Robot(n);
  FrictionParams fr;
  ModelPlant plant(rp, fr);
  SnakeEkf nominal(rp, fr), hypothesis(rp, fr);
  DiagnosisOptions o;
  o.threshold = 1e9;  // never declare: follow δ
  ResidualDetector det(n, o);
  State x0(n);
  for (int i = 0; i < joints; ++i) x0.q(3 + i) = 0.4 * std::sin(0.7 * i);
  plant.reset(x0);
  JointConditions lock;
  lock.clear(joints);
  lock.locked[fj] = true;
  lock.lock_angle(fj) = x0.q(3 + fj);
  plant.set_joint_conditions(lock);
  nominal.reset(x0);
  hypothesis.reset(x0);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0., sigma);
  Measurement y;
  y.known = KnownFaults{};
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(joints);
  const double T = 1e-3;
  const int angle = 3 + fj, rate = (n + 2) + 3 + fj;
  double worst = 0., largest = 0., phi_star = x0.q(angle);
  for (int k = 0; k < 100; ++k) {
    const double t = k * T;
    y.q = plant.state().q;
    for (int i = 0; i < n + 2; ++i) y.q(i) += noise(rng);
    Eigen::VectorXd tau_h = tau;
    if (k > 0) {  // the torque that holds the hypothesis' prior rate at 0, by a finite difference
      SnakeEkf trial0 = hypothesis, trial1 = hypothesis;
      tau_h(fj) = 0.;
      trial0.predict(tau_h, T);
      tau_h(fj) = 1.;
      trial1.predict(tau_h, T);
      const double r0 = trial0.eta()(rate), r1 = trial1.eta()(rate);
      tau_h(fj) = -r0 / (r1 - r0);
    }
    nominal.update(t, tau, y, plant.state());
    hypothesis.update(t, tau_h, y, plant.state());
    det.update(t, nominal, tau, JointMask(joints, false));
    if (k > 0) {  // D10: held
      Eigen::VectorXd hold = Eigen::VectorXd::Zero(2 * (n + 2));
      hold(angle) = phi_star - hypothesis.eta()(angle);
      hold(rate) = -hypothesis.eta()(rate);
      hypothesis.shift_estimate(hold);
    }
    if (det.statistics()(h_lock) == 0.) {  // D5: both restart, the lock at the nominal angle (D9)
      hypothesis.shift_estimate(nominal.eta() - hypothesis.eta());
      phi_star = nominal.eta()(angle);
    }
    const Eigen::VectorXd diff = hypothesis.eta() - nominal.eta();
    worst = std::max(worst, (diff - det.signature(h_lock)).norm());
    largest = std::max(largest, diff.norm());
    for (int i = 0; i < joints; ++i) tau(i) = amplitude * std::sin(3. * t + i);
    ActuatorCommand cmd;
    cmd.tau = tau;
    plant.step(cmd, T);
  }
  std::printf(
      "[ locked    ] a = %.4f N m, sigma %.4f: max |(eta_H - eta_N) - delta| = %.3g, max |eta_H - eta_N| = "
      "%.3g\n",
      amplitude, sigma, worst, largest);
  EXPECT_GT(largest, 1e-4) << "the lock must move the hypothesis filter";
  return worst / largest;
}

TEST(Diagnosis, LockedSignatureIsTheHypothesisFiltersMeanToFirstOrder) {
  const double r1 = LockedSignatureRemainder(0.004, 1e-2), r2 = LockedSignatureRemainder(0.001, 2.5e-3);
  EXPECT_LT(r2, 0.05) << "D8 with D2-D3 is the locked hypothesis filter's mean to first order";
  EXPECT_LT(r2, 0.5 * r1) << "the remainder is of second order in the fault";
}

// The detector on the statistics alone: with no fault g_j stays near 0; after joint 5 goes free it grows.
Scenario DiagPaperCase(const std::string& name, int n = 10) {
  Scenario s = LoadScenario(ResolveScenarioPath(name));
  s.plant.type = PlantType::kModel;
  if (n != s.robot.n) {
    s.robot.n = n;
    s.gains.K_phi = ControllerGains{}.K_phi;
  }
  return s;
}

struct DiagDetectionRun {
  Metrics m;
  double max_g_before = 0.;  // the largest statistic before the failure
};

DiagDetectionRun RunDiagWithDetector(Scenario s, double duration) {
  s.duration = duration;
  s.diagnosis.detector = DetectorKind::kResidual;
  Simulation sim(s);
  MetricsAccumulator acc;
  DiagDetectionRun r;
  const double onset = s.failures.empty() ? 1e9 : s.failures.front().at;
  while (sim.time() < duration - 1e-9 && sim.step()) {
    acc.add(sim.last_row());
    if (sim.time() < onset && sim.detector())
      r.max_g_before = std::max(r.max_g_before, sim.detector()->statistics().maxCoeff());
  }
  r.m = acc.finish(sim);
  return r;
}

// A jam of joint 5 at t = 5 s: declared locked, not free, within a second (Case 1, both references: the model
// the controller has; Case 3's friction mismatch makes locks slower to confirm:
// docs/reproduction/diagnosis.md).
TEST(Diagnosis, IsolatesALockedJointInTheClosedLoop) {
  for (const char* name : {"case1_right_turn", "case1_sine"}) {
    Scenario s = DiagPaperCase(name);
    FailureSpec f;
    f.joint = 4;
    f.at = 5.;
    f.mode = FailureMode::kLocked;
    s.failures = {f};
    const DiagDetectionRun r = RunDiagWithDetector(s, 8.);
    std::printf(
        "[ isolate   ] %s locked: detect_delay %.3f s, detected_joint %g, mode %g, false_alarms %g, max g "
        "before %.2f\n",
        name, r.m.get("detect_delay"), r.m.get("detected_joint"), r.m.get("detected_mode"),
        r.m.get("false_alarms"), r.max_g_before);
    EXPECT_FALSE(r.m.diverged) << name;
    EXPECT_EQ(r.m.get("detected_joint"), 5.) << name;
    EXPECT_EQ(r.m.get("detected_mode"), 2.) << name;  // locked
    EXPECT_LT(r.m.get("detect_delay"), 1.) << name;
    EXPECT_EQ(r.m.get("false_alarms"), 0.) << name;
    EXPECT_LT(r.max_g_before, s.diagnosis.threshold) << name;
  }
}

// Case 3 on Box2D, seed 1, healthy: at t ≈ 16.2-16.7 s the plant's Coulomb friction holds joint 5 still
// against a commanded −0.3 N m while the filter's model has it moving at −0.55 rad/s: to the data a lock
// (its statistic reaches ~230 nats, over the threshold for 0.23 s). No declaration: a lock must stay over
// its threshold for locked_dwell (0.4 s).
TEST(Diagnosis, NoFalseLockWhenFrictionHoldsAHealthyJoint) {
  Scenario s = LoadScenario(ResolveScenarioPath("case3_right_turn"));
  s.failures.clear();
  s.seed = 1;
  const DiagDetectionRun r = RunDiagWithDetector(s, 18.);
  std::printf("[ healthy   ] case3_right_turn box2d seed 1: false_alarms %g, max statistic %.1f\n",
              r.m.get("false_alarms"), r.m.get("max_detector_statistic"));
  EXPECT_FALSE(r.m.diverged);
  EXPECT_EQ(r.m.get("false_alarms"), 0.);
  EXPECT_GT(r.m.get("max_detector_statistic"), s.diagnosis.threshold)
      << "the stick this test is about (a locked statistic over the free hypotheses' threshold)";
}

TEST(Diagnosis, IsolatesAFreeJointInTheClosedLoop) {
  for (const char* name : {"case2_right_turn", "case3_right_turn"}) {
    Scenario s = DiagPaperCase(name);
    FailureSpec f;  // joint 5 free at t = 5 s
    f.joint = 4;
    f.at = 5.;
    s.failures = {f};
    const DiagDetectionRun r = RunDiagWithDetector(s, 10.);
    std::printf(
        "[ isolate   ] %s: detect_delay %.3f s, detected_joint %g, false_alarms %g, max g before %.2f\n",
        name, r.m.get("detect_delay"), r.m.get("detected_joint"), r.m.get("false_alarms"), r.max_g_before);
    EXPECT_FALSE(r.m.diverged) << name;
    EXPECT_EQ(r.m.get("detected_joint"), 5.) << name;
    EXPECT_EQ(r.m.get("detected_mode"), 1.) << name;
    EXPECT_LT(r.m.get("detect_delay"), 1.) << name;
    EXPECT_EQ(r.m.get("false_alarms"), 0.) << name;
    EXPECT_LT(r.max_g_before, s.diagnosis.threshold) << name;
  }
}

// The seam (Simulation::known_faults_at): `none` is never told, so the controller keeps commanding the failed
// joint and the estimator keeps its angle; the oracle is told at the failure, with the mode (locked here).
TEST(Diagnosis, NoneIsNeverToldAndTheOracleIsToldTheMode) {
  Scenario s = DiagPaperCase("case2_right_turn");
  s.duration = 2.;
  FailureSpec f;
  f.joint = 4;
  f.at = 1.;
  f.mode = FailureMode::kLocked;
  s.failures = {f};
  for (DetectorKind d : {DetectorKind::kNone, DetectorKind::kOracle}) {
    s.diagnosis.detector = d;
    Simulation sim(s);
    MetricsAccumulator acc;
    double tau_after = 0.;
    while (sim.time() < s.duration - 1e-9 && sim.step()) {
      acc.add(sim.last_row());
      if (sim.time() > f.at + 0.01) tau_after = std::max(tau_after, std::abs(sim.last_row().tau_cmd(4)));
    }
    const Metrics m = acc.finish(sim);
    if (d == DetectorKind::kNone) {
      EXPECT_FALSE(sim.last_row().known[4]);
      EXPECT_GT(tau_after, 0.) << "still commanded";
      EXPECT_TRUE(std::isnan(m.get("detect_delay")));
      EXPECT_NEAR(m.get("time_undetected"), 1., 2e-3);
    } else {
      EXPECT_TRUE(sim.known_faults().is_locked(4));
      EXPECT_EQ(tau_after, 0.) << "a known lock is not commanded";
      EXPECT_EQ(m.get("detect_delay"), 0.);
      EXPECT_EQ(m.get("detected_joint"), 5.);
      EXPECT_EQ(m.get("detected_mode"), 2.) << "locked";
      EXPECT_EQ(m.get("time_undetected"), 0.);
    }
  }
}

}  // namespace
}  // namespace snakesim
