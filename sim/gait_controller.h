#pragma once
#include <memory>
// A plain serpenoid gait: PD control of each joint towards the serpenoid shape, no head tracking.
//   τ_i = k_p (φ_i^r − φ_i) + k_d (φ̇_i^r − φ̇_i),  φ_i^r = α sin(v t − 2πT i/n),  φ̇_i^r its time derivative
// (sim/serpenoid.h: SerpenoidRate::kAngleDerivative, not eq. 14's rate).
// It moves the robot head-first (the body wave travels tailwards) and serves as a baseline.
#include "sim/controller.h"
#include "sim/serpenoid.h"

namespace snakesim {

struct GaitOptions {
  SerpenoidParams serpenoid;
  double kp = 2.0;  // [N m / rad]
  // [N m s / rad]; the held-torque loop needs kd·dt·λ_max(EᵀH⁻¹E) < 2 (λ_max ≈ 1.7e4 at n = 10)
  double kd = 0.05;
};

class GaitController : public Controller {
 public:
  GaitController(int n, GaitOptions options) : n_(n), options_(options) {}
  const ControlOutput& compute(double t, const State& x, const RefSample& ref,
                               const KnownFaults& known) override;
  std::string name() const override { return "gait"; }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<GaitController>(*this); }

 private:
  int n_;
  GaitOptions options_;
  Eigen::VectorXd phi_r_, phid_r_;  // workspaces: φʳ(t), dφʳ/dt
  ControlOutput out_;               // compute()'s answer
};

}  // namespace snakesim
