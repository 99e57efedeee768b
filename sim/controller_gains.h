#pragma once
// Tunables of the cost-descent controller (paper eqs. 9, 14, 15), defaults as in the paper:
//   V = ‖(ẇ^r − ẇ) + K_w1 (w^r − w)‖²_{K_w2} + ‖φ̇^r − φ̇‖²_{K_φ}            (paper eq. 9)
//   K_w1 = diag(2, 2, 3), K_w2 = diag(400, 400, 45), K_φ = diag(10, 20, …, 20)   (paper eq. 15)
//   φ̇^r from the serpenoid, α = π/6, v = 2, T = 1.5                            (paper eq. 14)
#include <Eigen/Core>
#include <limits>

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

}  // namespace snakesim
