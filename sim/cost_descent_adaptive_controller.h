#pragma once
#include <memory>
// The failure-aware cost-descent controller (this project's, not the paper's; argued in docs/model.md,
// "The failure-aware cost-descent controller"). It is the paper's controller (sim/cost_descent_controller.h,
// eqs. 7-15) with the cost V re-weighted for the joints that are still powered once some have failed:
//
//   V = ‖ė_w + K_w1 e_w‖²_{K_w2} + ‖φ̇ʳ − φ̇‖²_{K̃_φ}                                (paper eq. 9)
//   K̃_φ,j = w_f K_φ,j           for a failed joint j  (w_f = failed_phi_weight; the paper: 1)
//   K̃_φ,j = w_n K_φ,j           for a powered neighbour of a failed joint (w_n = neighbour_phi_weight)
//   α̃ = α ((n − 1) / (n − 1 − f))^p   with f failed joints (p = amplitude_exponent)   (eq. 14's α)
//   τ̃ = −B̃†(∂Ṽ/∂η)ᵀ − B̃† f                                                         (paper eq. 13)
//
// A failed joint is one the controller is told is free or locked (sim/known_faults.h).
// With no failed joint K̃_φ = K_φ and α̃ = α: the controller is the paper's bit for bit (the same object
// computes τ with the same gains; tests/test_adaptive_controller.cpp). The gains are recomputed only when
// the set of failed joints changes (set_gains() sets the base gains, as for the paper's controller).
#include "sim/controller.h"
#include "sim/cost_descent_controller.h"
#include "sim/robot.h"

namespace snakesim {

struct AdaptiveOptions {
  // K_φ of a failed joint × this: 0 stops asking the powered joints to drive the passive joint along the
  // serpenoid rate, which they can do only through the coupling and at the cost of the head's tracking.
  double failed_phi_weight = 0.;
  // K_φ of the powered joints next to a failed one × this (they carry the free joint's share of the wave).
  double neighbour_phi_weight = 1.;
  // α̃ = α ((n−1)/(n−1−f))^p: p = 0.5 keeps Σ α² over the powered joints (the undulation's "energy").
  double amplitude_exponent = 0.;
  double max_alpha = 1.2;  // α̃ ≤ this [rad]
};

class CostDescentAdaptiveController : public Controller {
 public:
  CostDescentAdaptiveController(const RobotParams& robot, const FrictionParams& friction,
                                const ControllerGains& gains = ControllerGains::Paper(),
                                const AdaptiveOptions& options = {});

  const ControlOutput& compute(double t, const State& x, const RefSample& ref,
                               const KnownFaults& known) override;
  std::string name() const override { return "cost_descent_adaptive"; }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<CostDescentAdaptiveController>(*this); }
  void set_gains(const ControllerGains& g) override;
  std::optional<ControllerGains> gains() const override { return base_; }

  // The gains this controller uses with `failed` (the base gains when nothing has failed).
  ControllerGains AdaptedGains(const JointMask& failed) const;
  const ControllerGains& active_gains() const { return active_; }
  const AdaptiveOptions& options() const { return options_; }

 private:
  int n_;
  AdaptiveOptions options_;
  ControllerGains base_, active_;
  JointMask last_failed_;  // the mask active_ was made for
  JointMask failed_;       // compute()'s: the joints known free or locked
  bool stale_ = true;
  CostDescentController inner_;
};

}  // namespace snakesim
