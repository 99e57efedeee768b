// A locked joint on both plants (the experiment of tests/test_plant_agreement.cpp with joint 5 locked): the
// model plant with the constraint in its equations of motion (reduced coordinates, docs/model.md eq. L3) is
// the reference; the Box2D plant holds the joint with closed revolute limits. Torques come from the same
// closed-loop serpenoid gait (k_p = 2, k_d = 0.05, α = π/6, v = 2, T = 1.5) on the other joints, run on the
// locked model plant, and 2 N m commanded on the locked joint itself, which the lock must absorb. Each 1 s
// window resets both plants to the recorded state and replays the recorded torques open loop.
// The remaining difference is Box2D's time discretisation: replayed with 4 world steps per plant step it
// shrinks about as dt (the last test, from the hard straight start at rest).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "sim/box2d_plant.h"
#include "sim/model_plant.h"

namespace snakesim {
namespace {

constexpr double kLaDt = 1e-3;
constexpr int kLaLocked = 4;  // joint 5

struct LaRecording {
  std::vector<State> states;
  std::vector<Eigen::VectorXd> tau;
};

JointConditions LaLock(int joints, double angle) {
  JointConditions c;
  c.clear(joints);
  c.locked[kLaLocked] = true;
  c.lock_angle(kLaLocked) = angle;
  return c;
}

LaRecording LaRunGait(const RobotParams& r, const State& s0, int steps) {
  ModelPlant plant(r, FrictionParams{});
  plant.set_joint_conditions(LaLock(r.n - 1, s0.q(3 + kLaLocked)));
  plant.reset(s0);
  LaRecording rec;
  ActuatorCommand cmd;
  cmd.tau.resize(r.n - 1);
  for (int k = 0; k < steps; ++k) {
    const State s = plant.state();
    for (int i = 1; i < r.n; ++i) {
      const double ph = 2. * k * kLaDt - 2. * M_PI * 1.5 * i / r.n;
      cmd.tau(i - 1) =
          2. * (M_PI / 6. * std::sin(ph) - s.q(2 + i)) + 0.05 * (M_PI / 3. * std::cos(ph) - s.qd(2 + i));
    }
    cmd.tau(kLaLocked) = 2.;
    rec.states.push_back(s);
    rec.tau.push_back(cmd.tau);
    plant.step(cmd, kLaDt);
  }
  rec.states.push_back(plant.state());
  return rec;
}

State LaReplay(Plant& plant, const LaRecording& rec, int k0, int steps, int sub = 1) {
  plant.set_joint_conditions(LaLock(plant.robot().n - 1, rec.states[k0].q(3 + kLaLocked)));
  plant.reset(rec.states[k0]);
  ActuatorCommand cmd;
  for (int k = k0; k < k0 + steps; ++k) {
    cmd.tau = rec.tau[k];
    for (int j = 0; j < sub; ++j) plant.step(cmd, kLaDt / sub);
  }
  return plant.state();
}

struct LaDifference {
  double head = 0., theta1 = 0., phi = 0., locked = 0.;
};

LaDifference LaCompare(const State& a, const State& b) {
  const int n = a.links();
  return {(a.q.head<2>() - b.q.head<2>()).norm(), std::abs(a.q(2) - b.q(2)),
          (a.q.tail(n - 1) - b.q.tail(n - 1)).cwiseAbs().maxCoeff(),
          std::abs(a.q(3 + kLaLocked) - b.q(3 + kLaLocked))};
}

State LaSerpenoidStart(int n) {
  State s(n);
  for (int i = 1; i < n; ++i) {
    const double ph = -2. * M_PI * 1.5 * i / n;
    s.q(2 + i) = M_PI / 6. * std::sin(ph);
    s.qd(2 + i) = i - 1 == kLaLocked ? 0. : M_PI / 3. * std::cos(ph);
  }
  return s;
}

TEST(PlantAgreementLocked, GaitWindowsAgree) {
  const RobotParams r;
  const int window = 1000, windows = 10;
  const LaRecording rec = LaRunGait(r, LaSerpenoidStart(r.n), window * windows);
  const double travelled = (rec.states.back().q.head<2>() - rec.states.front().q.head<2>()).norm();
  ASSERT_GT(travelled, 0.5) << "the gait should move the robot with a locked joint";
  EXPECT_EQ(rec.states.back().q(3 + kLaLocked), rec.states.front().q(3 + kLaLocked));
  ModelPlant model(r, FrictionParams{});
  Box2dPlant box2d(r, FrictionParams{}, PlantOptions{});
  LaDifference worst;
  for (int w = 0; w < windows; ++w) {
    const State a = LaReplay(model, rec, w * window, window), b = LaReplay(box2d, rec, w * window, window);
    ASSERT_LT((a.eta() - rec.states[(w + 1) * window].eta()).cwiseAbs().maxCoeff(), 1e-12);
    const LaDifference d = LaCompare(a, b);
    std::cout << "window " << w << ": head " << d.head << " m, θ_1 " << d.theta1 << " rad, φ " << d.phi
              << " rad, locked φ_5 " << d.locked << " rad\n";
    EXPECT_LT(d.head, 5e-3) << "window " << w;
    EXPECT_LT(d.theta1, 0.02) << "window " << w;
    EXPECT_LT(d.locked, 1e-4) << "window " << w;
    worst = {std::max(worst.head, d.head), std::max(worst.theta1, d.theta1), std::max(worst.phi, d.phi),
             std::max(worst.locked, d.locked)};
  }
  std::cout << "worst over " << windows << " windows: head " << worst.head << " m, θ_1 " << worst.theta1
            << " rad, φ " << worst.phi << " rad, locked joint " << worst.locked << " rad (travelled "
            << travelled << " m)\n";
  RecordProperty("worst_head_difference_m", std::to_string(worst.head));
  RecordProperty("worst_locked_angle_difference_rad", std::to_string(worst.locked));
}

TEST(PlantAgreementLocked, Box2dConvergesToModelAsDtShrinks) {
  const RobotParams r;
  const LaRecording rec = LaRunGait(r, State(r.n), 1000);  // straight start at rest: the hard transient
  Box2dPlant box2d(r, FrictionParams{}, PlantOptions{});
  const LaDifference d1 = LaCompare(rec.states.back(), LaReplay(box2d, rec, 0, 1000, 1));
  const LaDifference d4 = LaCompare(rec.states.back(), LaReplay(box2d, rec, 0, 1000, 4));
  std::cout << "locked joint 5, straight start, first second: head " << d1.head << " m at dt, " << d4.head
            << " m at dt/4; θ_1 " << d1.theta1 << " rad, " << d4.theta1 << " rad\n";
  EXPECT_LT(d4.head, 0.4 * d1.head);  // first order: 0.25
  EXPECT_LT(d4.theta1, 0.4 * d1.theta1);
}

}  // namespace
}  // namespace snakesim
