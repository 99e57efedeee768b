#include "sim/gait_controller.h"

namespace snakesim {

const ControlOutput& GaitController::compute(double t, const State& x, const RefSample&,
                                             const KnownFaults& known) {
  SerpenoidAnglesInto(options_.serpenoid, n_, t, phi_r_);
  SerpenoidRatesInto(options_.serpenoid, n_, t, SerpenoidRate::kAngleDerivative, phid_r_);
  ControlOutput& out = out_;
  out.tau = options_.kp * (phi_r_ - x.q.tail(n_ - 1)) + options_.kd * (phid_r_ - x.qd.tail(n_ - 1));
  for (int i = 0; i < n_ - 1; ++i)
    if (known.is_free(i) || known.is_locked(i)) out.tau(i) = 0.;
  return out;
}

}  // namespace snakesim
