// The implausible-jump check (Simulation::check_energy, sim/energy.h; issue 14): seeded faults, made by
// resetting the plant between control steps with a modified true state, are flagged as diverged with the
// reason "energy growth", before check_finite's velocity limit; healthy and braking runs are not. And the
// issue's real case: the paper's right turn at n = 50 on one Box2D world step a plant step is flagged near
// t = 15.4 s (docs/model.md "Long bodies on Box2D").
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <string>

#include "io/scenario_file.h"
#include "sim/energy.h"
#include "sim/simulation.h"
#include "sim/snake_dynamics.h"

namespace snakesim {
namespace {

// The paper's right turn with the true state on Box2D (n = 10, 100 s, one control step a plant step).
Scenario EnergyCheckScenario() {
  return LoadScenario(std::string(SNAKESIM_SOURCE_DIR) +
                      "/assets/scenarios/paper/case1_right_turn_truth.json");
}

// Multiplies every q̇ of the plant's state by `factor` (the seeded fault).
void EnergyCheckScaleRates(Simulation& sim, double factor) {
  State x = sim.true_state();
  x.qd *= factor;
  sim.plant().reset(x);
}

struct EnergyCheckRun {
  bool diverged = false;
  std::string reason;
  double t_end = 0.;   // time of the last step taken
  double max_qd = 0.;  // max |q̇| over the run
  long faults = 0;     // faults seeded
};

// Runs to the end or the divergence; before each control step with t in [from, until) applies the fault
// (`factor` on every q̇).
EnergyCheckRun EnergyCheckRunWithFault(const Scenario& s, double from, double until, double factor) {
  Simulation sim(s);
  EnergyCheckRun r;
  while (sim.time() < s.duration - 1e-9) {
    if (sim.time() >= from - 1e-9 && sim.time() < until - 1e-9) {
      EnergyCheckScaleRates(sim, factor);
      ++r.faults;
    }
    if (!sim.step()) break;
    r.t_end = sim.time();
    r.max_qd = std::max(r.max_qd, sim.true_state().qd.cwiseAbs().maxCoeff());
    if (sim.diverged()) break;
  }
  r.diverged = sim.diverged();
  r.reason = sim.divergence_message();
  return r;
}

// The check's T (the chain's velocity walk, sim/energy.h) is the model's kinetic energy ½ q̇ᵀ H(q) q̇
// (paper eq. 1's H, built by the closed form of sim/snake_dynamics.h) at random states and sizes.
TEST(EnergyCheck, KineticEnergyIsHalfQdotHQdot) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2., 2.);
  for (int n : {2, 3, 10, 25}) {
    RobotParams r;
    r.n = n;
    for (int trial = 0; trial < 5; ++trial) {
      State x(n);
      for (Eigen::Index i = 0; i < x.q.size(); ++i) {
        x.q(i) = u(rng);
        x.qd(i) = u(rng);
      }
      const Eigen::MatrixXd H = InertiaMatrix<double>(r, x.q);
      const double expected = 0.5 * x.qd.dot(H * x.qd);
      EXPECT_NEAR(KineticEnergy(r, x), expected, 1e-12 * std::max(1., expected)) << "n = " << n;
    }
  }
}

TEST(EnergyCheck, ASingleKickOfTheRatesIsFlaggedAtThatStep) {
  const Scenario s = EnergyCheckScenario();
  const EnergyCheckRun r = EnergyCheckRunWithFault(s, 2., 2. + 0.5 * s.control_dt(), 3.);
  EXPECT_EQ(r.faults, 1);
  ASSERT_TRUE(r.diverged);
  EXPECT_NE(r.reason.find("energy growth"), std::string::npos) << r.reason;
  // The step from t = 2 s (the kick) is the one flagged: it ends at 2 s + T_c.
  EXPECT_NEAR(r.t_end, 2. + s.control_dt(), 1e-9) << r.reason;
}

TEST(EnergyCheck, GeometricGrowthIsFlaggedWithinAFewStepsBeforeTheVelocityLimit) {
  const Scenario s = EnergyCheckScenario();
  const EnergyCheckRun r = EnergyCheckRunWithFault(s, 2., s.duration, 1.15);
  ASSERT_TRUE(r.diverged);
  EXPECT_NE(r.reason.find("energy growth"), std::string::npos) << r.reason;
  EXPECT_LE(r.faults, 30) << "flagged after " << r.faults << " steps of growth: " << r.reason;
  const double v_max = std::min(1e3, 1. / s.plant.dt);  // check_finite's limit
  EXPECT_LT(r.max_qd, 0.1 * v_max) << r.reason;
  std::cout << "flagged after " << r.faults << " steps of x1.15 growth, max |qd| " << r.max_qd << ": "
            << r.reason << "\n";
}

TEST(EnergyCheck, NoFalsePositiveWithoutAFaultOrWithABrakingFault) {
  const Scenario s = EnergyCheckScenario();
  const EnergyCheckRun healthy = EnergyCheckRunWithFault(s, s.duration + 1., s.duration + 1., 1.);
  EXPECT_FALSE(healthy.diverged) << healthy.reason;
  EXPECT_NEAR(healthy.t_end, s.duration, 1e-6);
  // Halving the rates once at t = 2 s, and at every control step over [5 s, 5.1 s).
  const EnergyCheckRun brake = EnergyCheckRunWithFault(s, 2., 2. + 0.5 * s.control_dt(), 0.5);
  EXPECT_FALSE(brake.diverged) << brake.reason;
  EXPECT_NEAR(brake.t_end, s.duration, 1e-6);
  const EnergyCheckRun brakes = EnergyCheckRunWithFault(s, 5., 5.1, 0.5);
  EXPECT_GT(brakes.faults, 50);
  EXPECT_FALSE(brakes.diverged) << brakes.reason;
  EXPECT_NEAR(brakes.t_end, s.duration, 1e-6);
}

TEST(EnergyCheck, RightTurnAtFiftyLinksOnOneWorldStepIsFlaggedNearFifteenSeconds) {
  // The run: n = 50 (Table I links, the default K_φ) on Box2D with one world step a plant step (the
  // rule takes 4), which reached φ̇ = 193 rad/s and ‖τ‖ = 3.8e4 N m at t ≈ 15.4 s unflagged.
  Scenario s = EnergyCheckScenario();
  s.robot.n = 50;
  s.gains.K_phi = Eigen::VectorXd();
  s.plant.box2d.substeps = 1;
  s.duration = 20.;
  const EnergyCheckRun r = EnergyCheckRunWithFault(s, s.duration + 1., s.duration + 1., 1.);
  ASSERT_TRUE(r.diverged);
  EXPECT_NE(r.reason.find("energy growth"), std::string::npos) << r.reason;
  EXPECT_GT(r.t_end, 14.);
  EXPECT_LT(r.t_end, 15.45) << r.reason;
  EXPECT_LT(r.max_qd, 193.) << r.reason;
  std::cout << r.reason << " (max |qd| " << r.max_qd << ")\n";
}

}  // namespace
}  // namespace snakesim
