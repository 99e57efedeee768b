// The serpenoid helpers of sim/serpenoid.h against the serpenoid angle itself: the time derivative of
// φʳ_i(t) = α sin(v t − 2πT i/n) by central finite differences (step h = 1e-5: truncation α v³ h²/6 < 1e-9
// for v < 3.5),
// and paper eq. 14's rate as printed, which is 2πT/n times that derivative.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/serpenoid.h"

namespace snakesim {
namespace {

TEST(Serpenoid, RatesMatchFiniteDifferencesOfTheAngle) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0., 1.);
  const double h = 1e-5;
  for (int trial = 0; trial < 20; ++trial) {
    SerpenoidParams s;
    s.alpha = 0.1 + 0.9 * u(rng);
    s.v = 0.5 + 3. * u(rng);
    s.T = 0.5 + 2. * u(rng);
    const int n = 2 + static_cast<int>(30. * u(rng));
    const double t = 60. * u(rng);
    Eigen::VectorXd plus, minus, d_dt, eq14;
    SerpenoidAnglesInto(s, n, t + h, plus);
    SerpenoidAnglesInto(s, n, t - h, minus);
    const Eigen::VectorXd fd = (plus - minus) / (2. * h);
    SerpenoidRatesInto(s, n, t, SerpenoidRate::kAngleDerivative, d_dt);
    SerpenoidRatesInto(s, n, t, SerpenoidRate::kPaperEq14, eq14);
    ASSERT_EQ(d_dt.size(), n - 1);
    ASSERT_EQ(eq14.size(), n - 1);
    // Tolerance: the truncation error plus rounding of the angles, α·ulp(v t)/h < 2e-9 for v t < 210.
    const double tol = 1e-8;
    EXPECT_LT((d_dt - fd).cwiseAbs().maxCoeff(), tol) << "n = " << n << ", t = " << t;
    const double k = 2. * M_PI * s.T / n;
    EXPECT_LT((eq14 - k * fd).cwiseAbs().maxCoeff(), k * tol) << "n = " << n << ", t = " << t;
  }
}

TEST(Serpenoid, IntoHelpersReuseTheCallersStorage) {
  SerpenoidParams s;
  Eigen::VectorXd out(9);
  const double* data = out.data();
  SerpenoidRatesInto(s, 10, 1.3, SerpenoidRate::kPaperEq14, out);
  EXPECT_EQ(out.data(), data);
  SerpenoidAnglesInto(s, 10, 1.3, out);
  EXPECT_EQ(out.data(), data);
}

}  // namespace
}  // namespace snakesim
