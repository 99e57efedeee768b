#pragma once
// Kinetic energy of the robot and the work of the joint torques, for the divergence check of a run
// (sim/simulation.cpp).
//
//   T = Σ_i ½ m ‖v_i + ω_i d ê(θ_i)‖² + ½ J ω_i²,
// with v_i the velocity of link i's geometric centre (the chain's walk, ChainVelocity in
// sim/snake_dynamics.h), ω_i = θ̇_i, θ_{i+1} = θ_i + φ_i, d the centre-of-mass offset and J the inertia about
// the centre of mass. Ground friction and inelastic contacts only take energy out, so over a control step of
// length T_c with the torque τ held
//   T(t + T_c) − T(t) ≤ W = T_c τᵀ (φ̇(t) + φ̇(t + T_c)) / 2     (the trapezoid rule for ∫ τᵀφ̇ dt),
// up to the integrator's error; a step that gains much more is a numerical explosion, not physics.
#include <cmath>

#include "sim/robot.h"
#include "sim/snake_dynamics.h"
#include "sim/state.h"

namespace snakesim {

// The divergence check (Simulation::check_energy, derivation there): the unexplained gain U and the energy
// scale T_ref before the step both leak by λ per control step (half-life ~14 steps), and the run is flagged
// when U > c T_ref + n m (0.1 m/s)². c is 5.4x the worst healthy U / T_ref measured (docs/model.md).
constexpr double kEnergyLeak = 0.95;      // λ
constexpr double kEnergyTolerance = 1.0;  // c

inline double KineticEnergy(const RobotParams& r, const State& s) {
  const int n = r.n;
  double theta = s.q(2), omega = s.qd(2);
  ChainVelocity<double> chain{s.qd(0), s.qd(1)};
  double T = 0.;
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      theta += s.q(2 + i);
      omega += s.qd(2 + i);
    }
    const double c = std::cos(theta), sn = std::sin(theta);
    double cx, cy;  // the geometric centre, then the centre of mass d ahead of it along e: + ω d ê
    chain.centre(c, sn, omega, r.l, cx, cy);
    const double mx = cx - omega * r.com_offset * sn, my = cy + omega * r.com_offset * c;
    T += 0.5 * r.m * (mx * mx + my * my) + 0.5 * r.J * omega * omega;
    chain.advance(c, sn, omega, r.l);
  }
  return T;
}

// W of one control step: the trapezoid rule with the joint rates before (qd0) and after (qd1).
inline double TorqueWork(const Eigen::VectorXd& tau, const State& before, const State& after, double Tc) {
  const Eigen::Index nj = tau.size();
  return 0.5 * Tc * tau.dot(before.qd.tail(nj) + after.qd.tail(nj));
}

}  // namespace snakesim
