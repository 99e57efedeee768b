#pragma once
// The cost-descent head-tracking controller (paper Sections III-IV).
//
//   V = ‖(ẇʳ − ẇ) + K_w1 (wʳ − w)‖²_{K_w2} + ‖φ̇ʳ − φ̇‖²_{K_φ}                      (paper eq. 9)
//   τ = −B†(∂V/∂η)ᵀ − B† f,   B† = (BᵀB)⁻¹Bᵀ                                       (paper eq. 7)
//   V̇ = −(∂V/∂η) B B† (∂V/∂η)ᵀ + (∂V/∂η)(I − B B†) f   (+ ∂V/∂t of the reference)  (paper eq. 8)
//   failed joints: their columns of B are removed, B̃, and τ̃ = −B̃†(∂V/∂η)ᵀ − B̃† f  (paper eqs. 10-13)
//   φ̇ʳ_i = (2πT/n) α v cos(v t − 2πT i/n)                                           (paper eq. 14)
//   gains K_w1, K_w2, K_φ and the serpenoid parameters: ControllerGains (paper eq. 15)
//
// Derivation. With η = [q; q̇], f = [q̇; −H⁻¹h] and B = [0; H⁻¹E] (paper eq. 5, model H, h of
// sim/snake_dynamics.h with the controller's own friction), the top block of B is zero, so
//   τ = argmin_τ ‖B τ + (∂V/∂η)ᵀ + f‖ = argmin_τ ‖H⁻¹E τ − (−(∂V/∂q̇)ᵀ + H⁻¹h)‖,
// the least-squares solution of an (n+2) × (n−1) system (n+2 × n−1−#failed with failed joints removed),
// solved here by Householder QR: B is of full column rank because H⁻¹ is invertible and E selects columns.
// With e_w = wʳ − w and s = ė_w + K_w1 e_w (all K diagonal):
//   ∂V/∂w = −2 K_w1 K_w2 s,   ∂V/∂ẇ = −2 K_w2 s,   ∂V/∂φ = 0,   ∂V/∂φ̇ = −2 K_φ (φ̇ʳ − φ̇).
// The heading component of e_w is wrapped to (−π, π] (so θ_1 may wind through full turns without the
// controller trying to unwind them); V is then continuous except where that error crosses ±π.
//
// The optional per-joint torque limit clamps each τ_i to [−limit, limit] after the least-squares solve
// (the clamped τ is no longer the minimiser). A failed joint's τ_i is exactly 0.
#include <Eigen/Dense>

#include "sim/controller.h"
#include "sim/robot.h"
#include "sim/snake_model.h"

namespace snakesim {

class CostDescentController : public Controller {
 public:
  CostDescentController(const RobotParams& robot, const FrictionParams& friction,
                        const ControllerGains& gains = ControllerGains::Paper());

  ControlOutput compute(double t, const State& x, const RefSample& ref, const JointMask& failed) override;
  std::string name() const override { return "cost_descent"; }
  void set_gains(const ControllerGains& g) override;
  ControllerGains gains() const override { return gains_; }

  // V (paper eq. 9) and its gradient (∂V/∂η)ᵀ ∈ R^{2n+4}, at time t (for φ̇ʳ) against ref.
  double cost(double t, const State& x, const RefSample& ref) const;
  Eigen::VectorXd cost_gradient(double t, const State& x, const RefSample& ref) const;
  const SnakeModel& model() const { return model_; }

 private:
  // s = ė_w + K_w1 e_w and δ = φ̇ʳ − φ̇ into s_, dphi_.
  void errors(double t, const State& x, const RefSample& ref, Eigen::Vector3d& s,
              Eigen::VectorXd& dphi) const;

  SnakeModel model_;
  ControllerGains gains_;
  Eigen::VectorXd K_phi_;  // n−1 diagonal entries of K_φ
  // Workspace, sized once so that compute() does not allocate (except in the model's H and h).
  Eigen::VectorXd dphi_, rhs_, tau_active_;
  Eigen::MatrixXd H_, HinvE_, A_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Eigen::HouseholderQR<Eigen::MatrixXd> qr_;
};

}  // namespace snakesim
