#pragma once
#include <memory>
// Pseudo-differentiator (paper Sec. VI): q̂ = the measured q, and q̂̇ from each measured component through
//   G(s) = s / (T s + 1),   T = 1 / (2π f_c),   f_c = 10 Hz (paper Sec. VI),
// a derivative rolled off above f_c. The paper prints the transfer function as 2π f_c s / (2π f_c s + 1);
// read literally that is T' s / (T' s + 1) with T' = 2π f_c, a high-pass with a 1/(2π·2π·10) Hz corner
// whose output is not a velocity, so the usual form above is used (docs/model.md says so too).
//
// Discretised with the bilinear (Tustin) map s → (2/T_s)(z − 1)/(z + 1) at the sample period T_s = t −
// t_prev:
//   (2T + T_s) v_k = 2 (y_k − y_{k−1}) − (T_s − 2T) v_{k−1},
// which follows a ramp exactly in steady state (v → its slope) and keeps the roll-off at f_c for any T_s.
// No model: it works without knowing friction or inertia, at the price of a lag (≈ T) and of passing
// measurement noise into q̂̇ with a gain of up to 1/T (at the Nyquist frequency: |G| = 1/T there).
//
// A failed joint's angle is not measured (Measurement::known.sensor_dropped): its φ̂_i is held at the last
// measured value and φ̂̇_i decays to 0 (the filter is fed the held value). The controller then works with a
// stale angle; the EKF is the estimator that reconstructs an unmeasured joint.
#include <Eigen/Core>

#include "sim/estimator.h"

namespace snakesim {

struct PseudoDiffOptions {
  double cutoff_hz = 10.;        // f_c [Hz] (paper Sec. VI)
  double time_constant() const;  // T = 1 / (2π f_c)
};

class PseudoDiffEstimator : public Estimator {
 public:
  explicit PseudoDiffEstimator(const PseudoDiffOptions& options = {});

  // Starts at x0's q with q̂̇ = x0's q̇ (the Simulation passes the true initial state).
  void reset(const State& x0) override;
  // tau_prev and truth are not read.
  const State& update(double t, const Eigen::VectorXd& tau_prev, const Measurement& y,
                      const State& truth) override;
  std::string name() const override { return "pseudo_diff"; }
  std::unique_ptr<Estimator> clone() const override { return std::make_unique<PseudoDiffEstimator>(*this); }

 private:
  PseudoDiffOptions options_;
  bool started_ = false;
  double t_prev_ = 0.;
  State est_;  // q̂ (last measured or held values), q̂̇
};

}  // namespace snakesim
