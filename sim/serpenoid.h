#pragma once
// The serpenoid joint reference (paper eq. 14 and its integral):
//   φ_i^r(t)  = α sin(v t − 2πT i / n),            i = 1..n−1
//   φ̇_i^r(t) = (2πT/n) α v cos(v t − 2πT i / n)   (paper eq. 14, as printed: note the factor 2πT/n)
// Eq. 14 is what the cost-descent controller tracks; the shape α sin(·) drives the open gait below. Eq. 14
// as printed is 2πT/n times the time derivative of the shape, dφ_i^r/dt = α v cos(v t − 2πT i/n), which is
// what the gait's PD loop tracks; SerpenoidRatesInto computes both, so the law lives here once.
#include <Eigen/Core>
#include <cmath>

namespace snakesim {

struct SerpenoidParams {
  double alpha = M_PI / 6.;  // amplitude α [rad] (paper Sec. V)
  double v = 2.;             // temporal frequency v [rad/s] (paper Sec. V)
  double T = 1.5;            // spatial frequency: periods along the body (paper Sec. V)
};

// Which serpenoid rate (header): the paper's eq. 14 as printed, or the time derivative of φ^r.
enum class SerpenoidRate {
  kPaperEq14,  // φ̇ʳ_i = (2πT/n) α v cos(v t − 2πT i/n): the cost-descent controller's reference
  kAngleDerivative,  // dφʳ_i/dt = α v cos(v t − 2πT i/n): the gait's PD reference
};

// 2πT/n: the phase step between neighbouring joints (the LOS gait's δ, sim/los_path_following.h).
inline double SerpenoidJointPhaseStep(const SerpenoidParams& s, int n) { return 2. * M_PI * s.T / n; }

// The serpenoid angle of joint i (1..n−1) at time t whose rate is `which`: α sin(v t − 2πT i/n) for
// kAngleDerivative (the shape), (2πT/n) α sin(v t − 2πT i/n) for kPaperEq14 (an antiderivative of eq. 14:
// the initial shape `serpenoid`, sim/scenario.h, and the reference of the paper's Fig. 3).
inline double SerpenoidAngle(const SerpenoidParams& s, int n, int i, double t, SerpenoidRate which) {
  const double amplitude = which == SerpenoidRate::kPaperEq14 ? (2. * M_PI * s.T / n) * s.alpha : s.alpha;
  return amplitude * std::sin(s.v * t - 2. * M_PI * s.T * i / n);
}

// φ^r_i = α sin(v t − 2πT i/n), i = 1..n−1, into phi (resized to n − 1: no allocation once it has that size).
inline void SerpenoidAnglesInto(const SerpenoidParams& s, int n, double t, Eigen::VectorXd& phi) {
  phi.resize(n - 1);
  for (int i = 1; i < n; ++i) phi(i - 1) = SerpenoidAngle(s, n, i, t, SerpenoidRate::kAngleDerivative);
}

// The serpenoid rate `which` at time t into phid (resized to n − 1: no allocation once it has that size).
inline void SerpenoidRatesInto(const SerpenoidParams& s, int n, double t, SerpenoidRate which,
                               Eigen::VectorXd& phid) {
  phid.resize(n - 1);
  const double k = SerpenoidJointPhaseStep(s, n);
  const double amplitude = (which == SerpenoidRate::kPaperEq14 ? k * s.alpha : s.alpha) * s.v;
  for (int i = 1; i < n; ++i) phid(i - 1) = amplitude * std::cos(s.v * t - k * i);
}

}  // namespace snakesim
