#pragma once
#include <memory>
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
// r = H⁻¹h + g, g = −(∂V/∂q̇)ᵀ; B̃ is of full column rank because H⁻¹ is invertible and E selects columns.
// Solved with one Cholesky factorisation of H and a thin QR of a k × |U| matrix (instead of n−1 solves with H
// and a QR of H⁻¹Ẽ: about 3× fewer operations at n = 10). Let U be the unactuated coordinates (x_h, y_h, θ_1
// and the failed joints' φ), A the rest, H_U = H[:, U] (k × |U|):
//   the residual H⁻¹E_A τ − r is orthogonal to range(H⁻¹E_A), whose complement is {z : E_Aᵀ H⁻¹ z = 0} =
//   range(H_U); so H⁻¹E_A τ = r − P_U r, P_U the orthogonal projector onto range(H_U), and multiplying by H
//     τ = [H (I − P_U) r]_A      (the U rows of H (I − P_U) r are 0),
//   with P_U = Q Qᵀ, Q an orthonormal basis of range(H_U) by classical Gram-Schmidt with one
//   re-orthogonalisation ("twice is enough": orthogonal to working precision), 3 columns when no joint has
//   failed; written out because Eigen's Householder QR costs more in overhead than in arithmetic at this
//   size. The normal equations of the same projection, (H_Uᵀ H_U)⁻¹ H_Uᵀ r = (H_Uᵀ H_U)⁻¹ (h_U + H_Uᵀ g),
//   would avoid H⁻¹ altogether but square H_U's condition number: 1e-9 relative error with the tail joints
//   failed, against 1e-13 here (long-double reference).
// The optional per-joint torque limit clamps each τ_i to [−limit, limit] after the least-squares solve
// (the clamped τ is no longer the minimiser). A failed joint's τ_i is exactly 0.
//
// Locked joints (KnownFaults::locked, docs/model.md eqs. L1-L7). The controller's model is then the
// constrained one: φ_L = φ_L*, φ̇_L = 0, q̈ = M_c (E τ − h) with M_c = S_R H_RR⁻¹ S_Rᵀ (R the other
// coordinates), so f_c = [q̇; −M_c h] and B_c = [0; M_c E]; τ_L moves nothing (its column of B_c is 0) and is
// no decision variable. B_c's rows of q̈_L are zero and so are f_c's, so in ‖B_c τ + (∂V/∂η)ᵀ + f_c‖ they are
// the constant −∂V/∂φ̇_L and drop out: τ minimises ‖H_RR⁻¹ E_RA τ − r_R‖, r_R = H_RR⁻¹ h_R + g_R, which is
// the computation above with H, h and g restricted to R (eq. L7): τ = [H_RR (I − P_U) r_R]_A. H and h are
// evaluated at the estimate with φ_L := lock_angle and φ̇_L := 0 (the constrained model's state). It is one
// code path: with no joint locked R is every coordinate, nothing is copied, and the arithmetic is the paper's
// operation for operation (tests/test_locked_controller.cpp compares it bit for bit with the computation
// written out before locks existed, and the reproduction goldens are unchanged).
// A joint told to be weak (KnownFaults::torque_scale s_j < 1; the oracle never tells) applies s_j times the
// command: min over the applied torques is the same problem, so the command is τ_j / s_j (before the limit).
#include <Eigen/Dense>
#include <vector>

#include "sim/controller.h"
#include "sim/robot.h"
#include "sim/small_cholesky.h"
#include "sim/snake_model.h"

namespace snakesim {

class CostDescentController : public Controller {
 public:
  CostDescentController(const RobotParams& robot, const FrictionParams& friction,
                        const ControllerGains& gains = ControllerGains::Paper());

  const ControlOutput& compute(double t, const State& x, const RefSample& ref,
                               const KnownFaults& known) override;
  std::string name() const override { return "cost_descent"; }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<CostDescentController>(*this); }
  void set_gains(const ControllerGains& g) override;
  std::optional<ControllerGains> gains() const override { return gains_; }

  // V (paper eq. 9) and its gradient (∂V/∂η)ᵀ ∈ R^{2n+4}, at time t (for φ̇ʳ) against ref.
  double cost(double t, const State& x, const RefSample& ref) const;
  Eigen::VectorXd cost_gradient(double t, const State& x, const RefSample& ref) const;
  const SnakeModel& model() const { return model_; }

 private:
  // U's columns of H projected out of r (CGS2, header), then tau = H r.
  void project_out(const Eigen::MatrixXd& H, Eigen::VectorXd& r, Eigen::VectorXd& tau);
  // s = ė_w + K_w1 e_w and δ = φ̇ʳ − φ̇ into s_, dphi_.
  void errors(double t, const State& x, const RefSample& ref, Eigen::Vector3d& s,
              Eigen::VectorXd& dphi) const;

  SnakeModel model_;
  ControllerGains gains_;
  Eigen::VectorXd K_phi_;  // n−1 diagonal entries of K_φ
  // Workspace, sized once (Q again when the failed joints change) so that compute() does not
  // allocate
  // (except in the model's H and h).
  Eigen::VectorXd dphi_, r_, tau_full_;
  ControlOutput out_;  // compute()'s answer
  Eigen::MatrixXd H_, Q_;
  std::vector<int> unactuated_;
  // Locked joints: R (the coordinates kept), H_RR, r_R and the constrained state.
  std::vector<int> kept_;
  Eigen::MatrixXd H_RR_;
  Eigen::VectorXd r_R_, q_c_, qd_c_;
  SmallCholesky chol_;  // H = L Lᵀ
};

}  // namespace snakesim
