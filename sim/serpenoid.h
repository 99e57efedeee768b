#pragma once
// The serpenoid joint reference (paper eq. 14 and its integral):
//   φ_i^r(t)  = α sin(v t − 2πT i / n),            i = 1..n−1
//   φ̇_i^r(t) = (2πT/n) α v cos(v t − 2πT i / n)   (paper eq. 14, as printed: note the factor 2πT/n)
// Eq. 14 is what the cost-descent controller tracks; the shape α sin(·) drives the open gait below.
#include <Eigen/Core>
#include <cmath>

namespace snakesim {

struct SerpenoidParams {
  double alpha = M_PI / 6.;  // amplitude α [rad] (paper Sec. V)
  double v = 2.;             // temporal frequency v [rad/s] (paper Sec. V)
  double T = 1.5;            // spatial frequency: periods along the body (paper Sec. V)
};

// φ^r_i = α sin(v t − 2πT i/n), i = 1..n−1.
inline Eigen::VectorXd SerpenoidAngles(const SerpenoidParams& s, int n, double t) {
  Eigen::VectorXd phi(n - 1);
  for (int i = 1; i < n; ++i) phi(i - 1) = s.alpha * std::sin(s.v * t - 2. * M_PI * s.T * i / n);
  return phi;
}

// φ̇^r_i of paper eq. 14.
inline Eigen::VectorXd SerpenoidRates(const SerpenoidParams& s, int n, double t) {
  Eigen::VectorXd phid(n - 1);
  const double k = 2. * M_PI * s.T / n;
  for (int i = 1; i < n; ++i) phid(i - 1) = k * s.alpha * s.v * std::cos(s.v * t - k * i);
  return phid;
}

}  // namespace snakesim
