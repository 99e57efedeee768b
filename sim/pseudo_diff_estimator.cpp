#include "sim/pseudo_diff_estimator.h"

#include <cmath>

namespace snakesim {

double PseudoDiffOptions::time_constant() const { return 1. / (2. * M_PI * cutoff_hz); }

PseudoDiffEstimator::PseudoDiffEstimator(const PseudoDiffOptions& options) : options_(options) {}

void PseudoDiffEstimator::reset(const State& x0) {
  est_ = x0;
  started_ = false;
  t_prev_ = 0.;
}

const State& PseudoDiffEstimator::update(double t, const Eigen::VectorXd&, const Measurement& y,
                                         const State&) {
  const Eigen::Index k = est_.q.size();
  // Component i of q is measured unless it is the angle of a joint flagged unmeasured (q = [x, y, θ_1, φ]).
  auto measured = [&](Eigen::Index i) {
    const Eigen::Index j = i - 3;
    return j < 0 || y.measured(static_cast<int>(j));
  };
  if (!started_) {
    // First sample: no period has elapsed; take the measured positions and keep the initial rates.
    for (Eigen::Index i = 0; i < k; ++i)
      if (measured(i)) est_.q(i) = y.q(i);
    started_ = true;
    t_prev_ = t;
    return est_;
  }
  const double Ts = t - t_prev_;
  t_prev_ = t;
  if (!(Ts > 0.)) return est_;
  const double T = options_.time_constant();
  const double a = 2. / (2. * T + Ts), b = (2. * T - Ts) / (2. * T + Ts);
  for (Eigen::Index i = 0; i < k; ++i) {
    const double yi = measured(i) ? y.q(i) : est_.q(i);  // an unmeasured angle: hold it
    est_.qd(i) = a * (yi - est_.q(i)) + b * est_.qd(i);
    est_.q(i) = yi;
  }
  return est_;
}

}  // namespace snakesim
