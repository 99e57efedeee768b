#pragma once
// Tunables of the cost-descent controller (paper eqs. 9, 14, 15), defaults as in the paper:
//   V = ‖(ẇ^r − ẇ) + K_w1 (w^r − w)‖²_{K_w2} + ‖φ̇^r − φ̇‖²_{K_φ}            (paper eq. 9)
//   K_w1 = diag(2, 2, 3), K_w2 = diag(400, 400, 45), K_φ = diag(10, 20, …, 20)   (paper eq. 15)
//   φ̇^r from the serpenoid, α = π/6, v = 2, T = 1.5                            (paper eq. 14)
#include <Eigen/Core>
#include <limits>
#include <string>

#include "sim/serpenoid.h"

namespace snakesim {

struct ControllerGains {
  Eigen::Vector3d K_w1 = Eigen::Vector3d(2., 2., 3.);       // paper eq. 15
  Eigen::Vector3d K_w2 = Eigen::Vector3d(400., 400., 45.);  // paper eq. 15
  Eigen::VectorXd K_phi;      // n−1 entries; empty means the paper's diag(10, 20, …, 20) (eq. 15)
  SerpenoidParams serpenoid;  // paper Sec. V
  double torque_limit = std::numeric_limits<double>::infinity();  // per-joint |τ_i| cap [N m]; ∞ = none
  // (The control period is the Simulation's, from Scenario::control_period: sim/simulation.h.)

  // K_φ for n links: the given entries, or the paper's diag(10, 20, …, 20).
  Eigen::VectorXd K_phi_for(int n) const {
    if (K_phi.size() == n - 1) return K_phi;
    Eigen::VectorXd k = Eigen::VectorXd::Constant(n - 1, 20.);
    k(0) = 10.;
    return k;
  }
  static ControllerGains Paper() { return ControllerGains{}; }
};

// Upper ends of the serpenoid's ranges: α in [0, π], v and T in [0, 1000].
constexpr double kMaxSerpenoidAlpha = 3.14159265358979323846;
constexpr double kMaxSerpenoidRate = 1e3;

// The one check of a gain set, for n links: every front end that sets gains calls it (the scenario file
// reader for controller.gains / controller.serpenoid, Session::set_gains, hence the window's requests,
// scripts and Python's Simulation.set_gains). K_w1, K_w2, K_φ entries finite and >= 0, K_φ of n − 1 entries
// (or none: the paper's), torque_limit > 0 (∞: none), α in [0, π], v and T in [0, 1000]. Returns "" or the
// first problem, named by its scenario key: "controller.gains.K_w1[0] = -1: must be a finite number >= 0".
std::string CheckGains(const ControllerGains& g, int n);

}  // namespace snakesim
