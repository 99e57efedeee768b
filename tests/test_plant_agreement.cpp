// The analytic model plant (reference, RK4) and the Box2D plant, driven by the same joint torques, must
// agree (docs/architecture.md, "Tests"). Torques come from a closed-loop serpenoid gait run on the model
// plant:
//   τ_i = k_p (φʳ_i − φ_i) + k_d (φ̇ʳ_i − φ̇_i),  φʳ_i(t) = α sin(v t − 2πT i/n),  i = 1..n−1,
// α = π/6, v = 2 rad/s, T = 1.5 (paper Sec. V), n = 10, Table I, dt = 1 ms, 10 s. Each 1 s window resets both
// plants to the recorded state at its start and replays the recorded torques open loop.
//
// Gains: the PD is sampled (τ held over a step), which is stable only for k_d dt λ_max(Eᵀ H⁻¹ E) < 2, and
// λ_max ≈ 1.7e4 (kg m²)⁻¹ for the straight 10-link chain (the light tail joints), so k_d = 0.2 N m s/rad
// diverges at 1 ms; k_d = 0.05 (0.85 of that margin), k_p = 2 N m/rad track the gait at ~0.2 m/s.
// Start: the serpenoid shape, φ(0) = φʳ(0), φ̇(0) = φ̇ʳ(0), head at rest. A straight start at rest gives ~1 N m
// torque steps whose millisecond response semi-implicit Euler at 1 ms does not resolve: the plants then
// differ by ~9 cm in the first window, and the difference shrinks as dt (last test), so it is Box2D's
// time discretisation and not a model difference.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "sim/box2d_plant.h"
#include "sim/model_plant.h"

namespace snakesim {
namespace {

constexpr double kStep = 1e-3;
constexpr double kAlpha = M_PI / 6., kV = 2., kT = 1.5;
constexpr double kKp = 2., kKd = 0.05;

double Phase(int i, int n, double t) { return kV * t - 2. * M_PI * kT * i / n; }

State SerpenoidStart(int n) {
  State s(n);
  for (int i = 1; i < n; ++i) {
    s.q(2 + i) = kAlpha * std::sin(Phase(i, n, 0.));
    s.qd(2 + i) = kAlpha * kV * std::cos(Phase(i, n, 0.));
  }
  return s;
}

struct Recording {
  std::vector<State> states;  // state before step k
  std::vector<Eigen::VectorXd> tau;
};

Recording RunGait(const RobotParams& r, const FrictionParams& f, const State& s0, int steps) {
  ModelPlant plant(r, f);
  plant.reset(s0);
  Recording rec;
  ActuatorCommand cmd;
  cmd.tau.resize(r.n - 1);
  for (int k = 0; k < steps; ++k) {
    const State s = plant.state();
    for (int i = 1; i < r.n; ++i) {
      const double ph = Phase(i, r.n, k * kStep);
      cmd.tau(i - 1) =
          kKp * (kAlpha * std::sin(ph) - s.q(2 + i)) + kKd * (kAlpha * kV * std::cos(ph) - s.qd(2 + i));
    }
    rec.states.push_back(s);
    rec.tau.push_back(cmd.tau);
    plant.step(cmd, kStep);
  }
  rec.states.push_back(plant.state());
  return rec;
}

// Replays rec.tau[k0, k0 + steps) from rec.states[k0], with `sub` plant steps per torque sample.
State ReplayOn(Plant& plant, const Recording& rec, int k0, int steps, int sub = 1) {
  plant.reset(rec.states[k0]);
  ActuatorCommand cmd;
  for (int k = k0; k < k0 + steps; ++k) {
    cmd.tau = rec.tau[k];
    for (int j = 0; j < sub; ++j) plant.step(cmd, kStep / sub);
  }
  return plant.state();
}

struct Difference {
  double head = 0.;    // |p_h| difference [m]
  double theta1 = 0.;  // |θ_1| difference [rad]
  double phi = 0.;     // max |φ_i| difference [rad]
};

Difference Compare(const State& a, const State& b) {
  const int n = a.links();
  return {(a.q.head<2>() - b.q.head<2>()).norm(), std::abs(a.q(2) - b.q(2)),
          (a.q.tail(n - 1) - b.q.tail(n - 1)).cwiseAbs().maxCoeff()};
}

TEST(PlantAgreement, SerpenoidGaitWindowsAgree) {
  const RobotParams r;
  const FrictionParams f;
  const int window = 1000, windows = 10;
  const Recording rec = RunGait(r, f, SerpenoidStart(r.n), window * windows);
  const double travelled = (rec.states.back().q.head<2>() - rec.states.front().q.head<2>()).norm();
  ASSERT_GT(travelled, 1.) << "the gait should move the robot";

  ModelPlant model(r, f);
  Box2dPlant box2d(r, f, PlantOptions{});
  Difference worst;
  for (int w = 0; w < windows; ++w) {
    const State a = ReplayOn(model, rec, w * window, window), b = ReplayOn(box2d, rec, w * window, window);
    // The model replay is the recording itself (same integrator, same torques).
    ASSERT_LT((a.eta() - rec.states[(w + 1) * window].eta()).cwiseAbs().maxCoeff(), 1e-12);
    const Difference d = Compare(a, b);
    std::cout << "window " << w << ": head " << d.head << " m, θ_1 " << d.theta1 << " rad, φ " << d.phi
              << " rad\n";
    EXPECT_LT(d.head, 5e-3) << "window " << w;
    EXPECT_LT(d.theta1, 0.02) << "window " << w;
    worst = {std::max(worst.head, d.head), std::max(worst.theta1, d.theta1), std::max(worst.phi, d.phi)};
  }
  std::cout << "worst over " << windows << " windows: head " << worst.head << " m, θ_1 " << worst.theta1
            << " rad, φ " << worst.phi << " rad (travelled " << travelled << " m)\n";
  RecordProperty("worst_head_difference_m", std::to_string(worst.head));
  RecordProperty("worst_theta1_difference_rad", std::to_string(worst.theta1));
  RecordProperty("worst_phi_difference_rad", std::to_string(worst.phi));
}

// From rest nothing but the joint torques acts, and Box2D's first step is v = dt M⁻¹(τ + constraint
// impulses): q̇/dt must be the model's q̈ = H⁻¹Eτ, which checks H (inertia, joint kinematics, sign of τ)
// without friction or integrator error. Box2D's first step has no warm start, so give it iterations.
TEST(PlantAgreement, FirstStepFromRestMatchesModelAcceleration) {
  const RobotParams r;
  const FrictionParams f;
  PlantOptions o;
  o.box2d.velocity_iterations = 500;
  Box2dPlant box2d(r, f, o);
  const SnakeModel model(r, f);
  State s = SerpenoidStart(r.n);
  s.qd.setZero();
  s.q(2) = 0.4;
  Eigen::VectorXd tau(r.n - 1);
  for (int i = 0; i < r.n - 1; ++i) tau(i) = 0.01 * std::cos(1.3 * i + 0.2);
  const Eigen::VectorXd qdd = model.qdd(s.q, s.qd, tau);
  const double dt = 1e-4;
  box2d.reset(s);
  ActuatorCommand cmd;
  cmd.tau = tau;
  box2d.step(cmd, dt);
  const Eigen::VectorXd qdd_box2d = box2d.state().qd / dt;
  const double rel = (qdd_box2d - qdd).norm() / qdd.norm();
  std::cout << "first step: |q̈_box2d − q̈_model| / |q̈_model| = " << rel << "\n";
  EXPECT_LT(rel, 1e-3);
}

TEST(PlantAgreement, Box2dConvergesToModelAsDtShrinks) {
  const RobotParams r;
  const FrictionParams f;
  const Recording rec = RunGait(r, f, State(r.n), 1000);  // straight start at rest: the hard transient
  Box2dPlant box2d(r, f, PlantOptions{});
  const Difference d1 = Compare(rec.states.back(), ReplayOn(box2d, rec, 0, 1000, 1));
  const Difference d4 = Compare(rec.states.back(), ReplayOn(box2d, rec, 0, 1000, 4));
  std::cout << "straight start, first second: head " << d1.head << " m at dt, " << d4.head
            << " m at dt/4; θ_1 " << d1.theta1 << " rad, " << d4.theta1 << " rad\n";
  EXPECT_LT(d4.head, 0.4 * d1.head);  // first order: 0.25
  EXPECT_LT(d4.theta1, 0.4 * d1.theta1);
}

}  // namespace
}  // namespace snakesim
