#include "sim/gait_controller.h"

namespace snakesim {

ControlOutput GaitController::compute(double t, const State& x, const RefSample&, const JointMask& failed) {
  const SerpenoidParams& s = options_.serpenoid;
  const Eigen::VectorXd phi_r = SerpenoidAngles(s, n_, t);
  Eigen::VectorXd phid_r(n_ - 1);
  for (int i = 1; i < n_; ++i) phid_r(i - 1) = s.alpha * s.v * std::cos(s.v * t - 2. * M_PI * s.T * i / n_);
  ControlOutput out;
  out.tau = options_.kp * (phi_r - x.q.tail(n_ - 1)) + options_.kd * (phid_r - x.qd.tail(n_ - 1));
  for (int i = 0; i < n_ - 1; ++i)
    if (failed[i]) out.tau(i) = 0.;
  return out;
}

}  // namespace snakesim
