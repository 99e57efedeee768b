// Failure modes on both plants (sim/failures.h, sim/plant.h JointConditions): each mode's defining property.
//   locked        φ̇_i = 0: exactly on the model plant (reduced coordinates, docs/model.md eq. L3), within
//                 1e-3 rad/s on Box2D (a rigid weld) over 20 s under 0.5 and 5 N m on the locked joint, from
//                 the second plant step on (the first, which jams the moving start without Box2D's warm
//                 start, within 5e-3 rad/s);
//                 the jam of eq. L5 keeps the other coordinates' generalised momentum; the constrained model
//                 plant balances energy, dT/dt = q̇ᵀ(Eτ + Q_f), at fourth order;
//   weak          applied = torque_scale × commanded, clamped at torque_limit;
//   intermittent  the applied torque is exactly 0 in the free phases and the command in the working ones,
//                 switching at the first control step at or after at + k(on + off) (+ on);
//   sensor modes  the measured column y_phi_i of the trace: frozen at its value at `at`, or φ_i + bias.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "sim/box2d_plant.h"
#include "sim/energy.h"
#include "sim/model_plant.h"
#include "sim/simulation.h"

namespace snakesim {
namespace {

constexpr double kFmDt = 1e-3;

// The serpenoid shape and its rates: a body in motion (head at rest).
State FmMovingStart(int n) {
  State s(n);
  for (int i = 1; i < n; ++i) {
    const double ph = -2. * M_PI * 1.5 * i / n;
    s.q(2 + i) = M_PI / 6. * std::sin(ph);
    s.qd(2 + i) = M_PI / 6. * 2. * std::cos(ph);
  }
  return s;
}

// A PD serpenoid gait on every joint (k_p = 2, k_d = 0.05, as tests/test_plant_agreement.cpp) and `push` N m
// on joint `locked` (which the lock must hold whatever the torque).
Eigen::VectorXd FmGaitTorque(const State& s, double t, int locked, double push) {
  const int n = s.links();
  Eigen::VectorXd tau(n - 1);
  for (int i = 1; i < n; ++i) {
    const double ph = 2. * t - 2. * M_PI * 1.5 * i / n;
    tau(i - 1) =
        2. * (M_PI / 6. * std::sin(ph) - s.q(2 + i)) + 0.05 * (M_PI / 3. * std::cos(ph) - s.qd(2 + i));
  }
  tau(locked) = push;
  return tau;
}

JointConditions FmLocked(int joints, int j, double angle) {
  JointConditions c;
  c.clear(joints);
  c.locked[j] = true;
  c.lock_angle(j) = angle;
  return c;
}

struct LockRun {
  double first_rate = 0.;  // |φ̇_j| after the first step (the jam of the moving start) [rad/s]
  double max_rate = 0.;    // max |φ̇_j| over the rest of the run [rad/s]
  double max_drift = 0.;   // max |φ_j − φ_j*| [rad]
  double travelled = 0.;   // head displacement [m]
};

// 20 s of the gait with joint j locked where it starts and `push` N m commanded on it.
LockRun RunLocked(Plant& plant, int j, double push, double seconds = 20.) {
  const int n = plant.robot().n;
  const State s0 = FmMovingStart(n);
  plant.set_joint_conditions(FmLocked(n - 1, j, s0.q(3 + j)));
  plant.reset(s0);
  LockRun r;
  ActuatorCommand cmd;
  State s = plant.state();
  const int steps = static_cast<int>(std::lround(seconds / kFmDt));
  for (int k = 0; k < steps; ++k) {
    cmd.tau = FmGaitTorque(s, k * kFmDt, j, push);
    plant.step(cmd, kFmDt);
    plant.state_into(s);
    (k == 0 ? r.first_rate : r.max_rate) =
        std::max(k == 0 ? r.first_rate : r.max_rate, std::abs(s.qd(3 + j)));
    r.max_drift = std::max(r.max_drift, std::abs(s.q(3 + j) - s0.q(3 + j)));
  }
  r.travelled = (s.q.head<2>() - s0.q.head<2>()).norm();
  return r;
}

TEST(FailureModes, LockedJointHasExactlyZeroRateOnTheModelPlant) {
  const RobotParams rp;
  ModelPlant plant(rp, FrictionParams{});
  const LockRun r = RunLocked(plant, 4, 5.);
  EXPECT_EQ(r.first_rate, 0.) << "the jam of eq. L5 stops the joint at once";
  std::cout << "model plant, joint 5 locked, 5 N m on it, 20 s: max |φ̇_5| = " << r.max_rate
            << " rad/s, max |φ_5 − φ_5*| = " << r.max_drift << " rad, head moved " << r.travelled << " m\n";
  EXPECT_LE(r.max_rate, 1e-9);
  EXPECT_EQ(r.max_drift, 0.);  // exactly: q̇_L = 0 in every RK4 stage
  EXPECT_GT(r.travelled, 0.1) << "the other joints should move the robot";
}

TEST(FailureModes, LockedJointHoldsOnBox2d) {
  const RobotParams rp;
  Box2dPlant plant(rp, FrictionParams{}, PlantOptions{});
  for (double push : {0.5, 5.}) {
    const LockRun r = RunLocked(plant, 4, push);
    std::cout << "box2d plant, joint 5 locked, " << push << " N m on it, 20 s: |φ̇_5| " << r.first_rate
              << " rad/s after the first step (the jam, no warm start), then max " << r.max_rate
              << " rad/s; max |φ_5 − φ_5*| = " << r.max_drift << " rad, head moved " << r.travelled << " m\n";
    RecordProperty(push < 1. ? "box2d_lock_rate_0_5Nm" : "box2d_lock_rate_5Nm", std::to_string(r.max_rate));
    EXPECT_LE(r.max_rate, 1e-3) << push << " N m";
    EXPECT_LE(r.first_rate, 5e-3) << push << " N m";
    EXPECT_LE(r.max_drift, 1e-3) << push << " N m";
    EXPECT_GT(r.travelled, 0.1);
  }
}

TEST(FailureModes, UnlockingRestoresTheFreeJointOnBothPlants) {
  const RobotParams rp;
  ModelPlant model(rp, FrictionParams{});
  Box2dPlant box2d(rp, FrictionParams{}, PlantOptions{});
  for (Plant* p : {static_cast<Plant*>(&model), static_cast<Plant*>(&box2d)}) {
    RunLocked(*p, 4, 0.5, 0.5);
    JointConditions c;
    c.clear(rp.n - 1);
    p->set_joint_conditions(c);
    ActuatorCommand cmd;
    cmd.tau = Eigen::VectorXd::Zero(rp.n - 1);
    cmd.tau(4) = 0.05;
    double moved = 0.;
    const double phi0 = p->state().q(7);
    for (int k = 0; k < 100; ++k) {
      p->step(cmd, kFmDt);
      moved = std::max(moved, std::abs(p->state().q(7) - phi0));
    }
    EXPECT_GT(moved, 1e-3) << p->name() << ": the released joint should turn under its torque";
  }
}

// Locking a moving joint: (H q̇)_R is kept and q̇_L = 0 (eq. L5), and kinetic energy is lost (inelastic).
TEST(FailureModes, JamKeepsTheOtherCoordinatesMomentum) {
  const RobotParams rp;
  ModelPlant plant(rp, FrictionParams{});
  const SnakeModel model(rp, FrictionParams{});
  State s = FmMovingStart(rp.n);
  s.qd(0) = 0.05, s.qd(2) = 0.3;
  plant.reset(s);
  plant.set_joint_conditions(FmLocked(rp.n - 1, 3, s.q(6)));
  const State a = plant.state();
  EXPECT_EQ(a.qd(6), 0.);
  EXPECT_EQ(a.q, s.q);
  const Eigen::MatrixXd H = model.H(s.q);
  const Eigen::VectorXd p0 = H * s.qd, p1 = H * a.qd;
  for (int i = 0; i < rp.n + 2; ++i)
    if (i != 6) {
      EXPECT_NEAR(p1(i), p0(i), 1e-12 * (1. + std::abs(p0(i)))) << "coordinate " << i;
    }
  EXPECT_LT(KineticEnergy(rp, a), KineticEnergy(rp, s));
}

// dT/dt = q̇ᵀ(Eτ + Q_f) on the constrained model plant (the lock's reaction does no work: q̇_L = 0), by
// Simpson's rule over pairs of RK4 steps; the error converges at fourth order. Q_f = h(no friction) − h.
double LockedEnergyBalanceError(double dt) {
  const RobotParams rp;
  const FrictionParams fp;
  FrictionParams none = fp;
  none.c_t = none.c_n = none.c_theta = 0.;
  ModelPlant plant(rp, fp);
  const SnakeModel with(rp, fp), without(rp, none);
  const int n = rp.n;
  State s = FmMovingStart(n);
  s.qd(3 + 2) = s.qd(3 + 6) = 0.;
  plant.set_joint_conditions([&] {
    JointConditions c = FmLocked(n - 1, 2, s.q(5));
    c.locked[6] = true;
    c.lock_angle(6) = s.q(9);
    return c;
  }());
  plant.reset(s);
  const double T0 = KineticEnergy(rp, plant.state());
  ActuatorCommand cmd;
  auto power = [&](const State& x) {
    const Eigen::VectorXd Qf = without.h(x.q, x.qd) - with.h(x.q, x.qd);
    return x.qd.dot(with.E() * cmd.tau + Qf);
  };
  double work = 0., worst = 0.;
  const int steps = static_cast<int>(std::lround(2.0 / dt));
  for (int k = 0; k < steps; k += 2) {
    cmd.tau = Eigen::VectorXd(n - 1);
    for (int i = 0; i < n - 1; ++i) cmd.tau(i) = 0.05 * std::sin(2. * k * dt - 0.9 * i);
    const State a = plant.state();
    plant.step(cmd, dt);
    const State m = plant.state();
    plant.step(cmd, dt);
    const State b = plant.state();
    work += dt / 3. * (power(a) + 4. * power(m) + power(b));
    worst = std::max(worst, std::abs(KineticEnergy(rp, b) - T0 - work));
  }
  return worst;
}

TEST(FailureModes, ConstrainedModelPlantBalancesEnergy) {
  const double e1 = LockedEnergyBalanceError(1e-3), e2 = LockedEnergyBalanceError(5e-4);
  std::cout << "joints 3 and 7 locked: worst |ΔT − work| over 2 s = " << e1 << " J at 1 ms, " << e2
            << " J at 0.5 ms (ratio " << e1 / e2 << ")\n";
  EXPECT_LT(e1, 1e-6);
  EXPECT_GT(e1 / e2, 8.);  // fourth order: ~16
}

// A weak joint on both plants: applied = clamp(scale × commanded, ±limit); a free one applies 0.
TEST(FailureModes, WeakJointAppliesTheScaledTorque) {
  const RobotParams rp;
  ModelPlant model(rp, FrictionParams{});
  Box2dPlant box2d(rp, FrictionParams{}, PlantOptions{});
  for (Plant* p : {static_cast<Plant*>(&model), static_cast<Plant*>(&box2d)}) {
    JointConditions c;
    c.clear(rp.n - 1);
    c.torque_scale(2) = 0.3;
    c.torque_scale(5) = 0.5;
    c.torque_limit(5) = 0.005;
    c.free[7] = true;
    p->set_joint_conditions(c);
    p->reset(FmMovingStart(rp.n));
    ActuatorCommand cmd;
    cmd.tau = Eigen::VectorXd::LinSpaced(rp.n - 1, -0.04, 0.05);
    p->step(cmd, kFmDt);
    const Eigen::VectorXd& a = p->applied_torque();
    for (int j = 0; j < rp.n - 1; ++j) {
      const double want = j == 2   ? 0.3 * cmd.tau(j)
                          : j == 5 ? std::clamp(0.5 * cmd.tau(j), -0.005, 0.005)
                          : j == 7 ? 0.
                                   : cmd.tau(j);
      EXPECT_EQ(a(j), want) << p->name() << " joint " << j + 1;
    }
    EXPECT_EQ(a(5), 0.005) << "the cap should act on joint 6 (0.5 × " << cmd.tau(5) << ")";
  }
}

Scenario FmScenario(PlantType plant) {
  Scenario s;
  s.plant.type = plant;
  s.controller = ControllerKind::kCostDescent;
  s.reference.kind = ReferenceKind::kRightTurn;
  s.initial.theta_1 = M_PI + M_PI / 6.;
  s.initial.shape = InitialShape::kSerpenoid;
  s.control_period = 0.01;
  return s;
}

class FailureModesOnPlant : public ::testing::TestWithParam<PlantType> {};

TEST_P(FailureModesOnPlant, WeakJointInTheTrace) {
  Scenario s = FmScenario(GetParam());
  s.duration = 1.;
  FailureSpec f;
  f.joint = 3, f.at = 0.2, f.mode = FailureMode::kWeak, f.torque_scale = 0.25;
  s.failures = {f};
  Simulation sim(s);
  int weak_rows = 0;
  while (sim.time() < s.duration - 1e-9) {
    ASSERT_TRUE(sim.step()) << sim.divergence_message();
    const TraceRow& r = sim.last_row();
    const bool weak = r.t >= 0.2 - 1e-12;
    EXPECT_EQ(r.fault[3], weak ? FaultCode(FailureMode::kWeak) : 0) << "t = " << r.t;
    // The controller is not told (the oracle tells nothing of a weak joint): it commands as if healthy.
    EXPECT_EQ(sim.known_faults().scale(3), 1.);
    if (weak) {
      ++weak_rows;
      EXPECT_NEAR(r.tau(3), 0.25 * r.tau_cmd(3), 1e-15 * (1. + std::abs(r.tau_cmd(3)))) << "t = " << r.t;
    } else {
      EXPECT_NEAR(r.tau(3), r.tau_cmd(3), 1e-15 * (1. + std::abs(r.tau_cmd(3))));  // a mean of 10 steps
    }
  }
  EXPECT_EQ(weak_rows, 80);
}

TEST_P(FailureModesOnPlant, IntermittentJointSwitchesAtItsTimes) {
  Scenario s = FmScenario(GetParam());
  s.duration = 2.;
  FailureSpec f;
  f.joint = 6, f.at = 0.25, f.mode = FailureMode::kIntermittent, f.on = 0.3, f.off = 0.45;
  s.failures = {f};
  Simulation sim(s);
  std::vector<double> switches;
  bool was_free = false;
  while (sim.time() < s.duration - 1e-9) {
    ASSERT_TRUE(sim.step()) << sim.divergence_message();
    const TraceRow& r = sim.last_row();
    const double since = r.t - 0.25;
    const bool free = since >= -1e-12 && std::fmod(since + 1e-12, 0.75) < 0.3;
    EXPECT_EQ(sim.known_faults().is_free(6), free) << "t = " << r.t;
    if (free) {
      EXPECT_EQ(r.tau(6), 0.) << "t = " << r.t;
      EXPECT_EQ(r.tau_cmd(6), 0.) << "t = " << r.t;  // the controller is told (oracle)
      EXPECT_TRUE(std::isnan(r.y_phi(6))) << "the angle data is lost while free, t = " << r.t;
    } else {
      EXPECT_NEAR(r.tau(6), r.tau_cmd(6), 1e-15 * (1. + std::abs(r.tau_cmd(6)))) << "t = " << r.t;
      EXPECT_EQ(r.y_phi(6), r.x.q(9)) << "t = " << r.t;
    }
    if (free != was_free) switches.push_back(r.t);
    was_free = free;
    if (r.t >= 0.25) {
      EXPECT_EQ(r.fault[6], FaultCode(FailureMode::kIntermittent));
    }
  }
  const std::vector<double> want = {0.25, 0.55, 1.0, 1.3, 1.75};
  ASSERT_EQ(switches.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) EXPECT_NEAR(switches[k], want[k], 1e-9) << "switch " << k;
}

TEST_P(FailureModesOnPlant, SensorFaultsShowInTheMeasuredColumn) {
  Scenario s = FmScenario(GetParam());
  s.duration = 1.;
  FailureSpec frozen, bias;
  frozen.joint = 2, frozen.at = 0.3, frozen.mode = FailureMode::kSensorFrozen;
  bias.joint = 5, bias.at = 0.5, bias.mode = FailureMode::kSensorBias, bias.bias = -0.15;
  s.failures = {frozen, bias};
  Simulation sim(s);
  double held = std::numeric_limits<double>::quiet_NaN();
  while (sim.time() < s.duration - 1e-9) {
    ASSERT_TRUE(sim.step()) << sim.divergence_message();
    const TraceRow& r = sim.last_row();
    // The actuators work: nothing is told, the torques are as commanded, every angle measured.
    EXPECT_FALSE(sim.known_faults().is_free(2) || sim.known_faults().is_dropped(2));
    EXPECT_NEAR(r.tau(2), r.tau_cmd(2), 1e-15 * (1. + std::abs(r.tau_cmd(2))));
    if (r.t < 0.3 - 1e-12) {
      EXPECT_EQ(r.y_phi(2), r.x.q(5));
    } else {
      if (std::isnan(held)) {
        held = r.y_phi(2);
        EXPECT_EQ(held, r.x.q(5)) << "frozen at its value at `at`";
      }
      EXPECT_EQ(r.y_phi(2), held) << "t = " << r.t;
    }
    EXPECT_EQ(r.y_phi(5), r.x.q(8) + (r.t >= 0.5 - 1e-12 ? -0.15 : 0.)) << "t = " << r.t;
  }
  EXPECT_GT(std::abs(sim.true_state().q(5) - held), 1e-3) << "the joint should have moved on";
}

TEST_P(FailureModesOnPlant, LockedJointThroughTheSimulation) {
  Scenario s = FmScenario(GetParam());
  s.duration = 2.;
  FailureSpec f;
  f.joint = 4, f.at = 0.5, f.mode = FailureMode::kLocked;
  s.failures = {f};
  Simulation sim(s);
  double lock = std::numeric_limits<double>::quiet_NaN(), worst = 0.;
  while (sim.time() < s.duration - 1e-9) {
    if (std::abs(sim.time() - 0.5) < 1e-9) lock = sim.true_state().q(7);
    ASSERT_TRUE(sim.step()) << sim.divergence_message();
    const TraceRow& r = sim.last_row();
    if (r.t < 0.5 - 1e-12) continue;
    EXPECT_TRUE(sim.known_faults().is_locked(4));
    EXPECT_EQ(sim.known_faults().lock_angle(4), lock);
    EXPECT_FALSE(sim.known_faults().is_dropped(4)) << "a locked joint's angle is still measured";
    EXPECT_EQ(r.tau_cmd(4), 0.) << "τ_5 is not a decision variable";
    EXPECT_EQ(r.y_phi(4), r.x.q(7));
    if (r.t > 0.5 + 1e-9) worst = std::max(worst, std::abs(r.x.qd(7)));
  }
  std::cout << sim.plant().name() << ": locked at " << lock << " rad, worst |φ̇_5| " << worst << " rad/s\n";
  EXPECT_LE(worst, GetParam() == PlantType::kModel ? 1e-9 : 1e-3);
}

TEST_P(FailureModesOnPlant, ReleasedLockTurnsFree) {
  Scenario s = FmScenario(GetParam());
  s.duration = 1.5;
  FailureSpec f;
  f.joint = 4, f.at = 0.2, f.mode = FailureMode::kLocked, f.release = true, f.release_after = 0.5;
  s.failures = {f};
  Simulation sim(s);
  while (sim.time() < s.duration - 1e-9) {
    ASSERT_TRUE(sim.step()) << sim.divergence_message();
    const TraceRow& r = sim.last_row();
    const bool locked = r.t >= 0.2 - 1e-12 && r.t < 0.7 - 1e-12, free = r.t >= 0.7 - 1e-12;
    EXPECT_EQ(sim.known_faults().is_locked(4), locked) << "t = " << r.t;
    EXPECT_EQ(sim.known_faults().is_free(4), free) << "t = " << r.t;
    EXPECT_EQ(sim.joint_conditions().is_free(4), free) << "t = " << r.t;
    if (free) {
      EXPECT_EQ(r.tau(4), 0.);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothPlants, FailureModesOnPlant,
                         ::testing::Values(PlantType::kModel, PlantType::kBox2d),
                         [](const auto& info) { return std::string(ToString(info.param)); });

}  // namespace
}  // namespace snakesim
