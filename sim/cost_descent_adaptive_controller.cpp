#include "sim/cost_descent_adaptive_controller.h"

#include <algorithm>
#include <cmath>

namespace snakesim {

CostDescentAdaptiveController::CostDescentAdaptiveController(const RobotParams& robot,
                                                             const FrictionParams& friction,
                                                             const ControllerGains& gains,
                                                             const AdaptiveOptions& options)
    : n_(robot.n), options_(options), base_(gains), active_(gains), inner_(robot, friction, gains) {
  last_failed_.reserve(robot.n - 1);
}

void CostDescentAdaptiveController::set_gains(const ControllerGains& g) {
  base_ = g;
  stale_ = true;
}

ControllerGains CostDescentAdaptiveController::AdaptedGains(const JointMask& failed) const {
  const int nj = n_ - 1;
  auto is_failed = [&failed](int j) { return j < static_cast<int>(failed.size()) && failed[j]; };
  int f = 0;
  for (int j = 0; j < nj; ++j) f += is_failed(j) ? 1 : 0;
  if (f == 0) return base_;  // the paper's controller, unchanged
  ControllerGains g = base_;
  Eigen::VectorXd k = base_.K_phi_for(n_);
  for (int j = 0; j < nj; ++j) {
    if (is_failed(j)) {
      k(j) *= options_.failed_phi_weight;
    } else if ((j > 0 && is_failed(j - 1)) || (j + 1 < nj && is_failed(j + 1))) {
      k(j) *= options_.neighbour_phi_weight;
    }
  }
  g.K_phi = k;
  if (f < nj && options_.amplitude_exponent != 0.) {
    const double scale = std::pow(static_cast<double>(nj) / (nj - f), options_.amplitude_exponent);
    g.serpenoid.alpha = std::min(options_.max_alpha, base_.serpenoid.alpha * scale);
  }
  return g;
}

const ControlOutput& CostDescentAdaptiveController::compute(double t, const State& x, const RefSample& ref,
                                                            const KnownFaults& known) {
  // Its "failed" joints: those it cannot drive (free or locked).
  failed_.resize(known.free.size());
  for (std::size_t j = 0; j < failed_.size(); ++j)
    failed_[j] = known.is_free(static_cast<int>(j)) || known.is_locked(static_cast<int>(j));
  const JointMask& failed = failed_;
  if (stale_ || failed != last_failed_) {
    // (Only when the failures or the base gains change: the per-step path allocates nothing.)
    last_failed_ = failed;
    active_ = AdaptedGains(failed);
    inner_.set_gains(active_);
    stale_ = false;
  }
  return inner_.compute(t, x, ref, known);
}

}  // namespace snakesim
