#pragma once
// A spring pulling a point of one link towards a world point: the app's Ctrl + drag (as the Box2D testbed's
// mouse joint and MuJoCo's perturbation), and the scripts' `drag` verb. With p the grabbed point (the link
// frame's `local`: origin at the link's geometric centre, x along e(θ_i)) and ṗ its velocity,
//   F = k (target − p) − c ṗ,   clamped to ‖F‖ ≤ max_force,
// applied at p before every world step (Box2dPlant::set_perturbation). Box2D plant only: the analytic model
// of eqs. 1-5 has no external forces, and the model plant refuses a drag (session/session.h set_drag). Its
// work over a plant step, Σ_k h (F · ṗ)_trapezoid, is Box2dPlant::perturbation_work(): the energy check of a
// run counts it with the torques' work (sim/energy.h, sim/simulation.cpp).
#include <Eigen/Core>

namespace snakesim {

struct Perturbation {
  int link = 0;                                      // 0-based, 0 = head link
  Eigen::Vector2d local = Eigen::Vector2d::Zero();   // grabbed point, link frame [m]
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  // where it is pulled, world frame [m]
  double stiffness = 50.;                            // k [N/m]
  double damping = 2.;                               // c [N s/m]
  double max_force = 50.;                            // [N]
};

}  // namespace snakesim
