// The pseudo-differentiator of paper Sec. VI (sim/pseudo_diff_estimator.h) against the continuous filter
// s / (T s + 1) it discretises, and its scenario keys.
#include <gtest/gtest.h>

#include <cmath>

#include "io/scenario_file.h"
#include "sim/pseudo_diff_estimator.h"
#include "sim/simulation.h"

namespace snakesim {
namespace {

// One q with n = 2 links (x_h, y_h, θ_1, φ_1), every component set to v.
Measurement AllEqual(double v) {
  Measurement m;
  m.q = Eigen::VectorXd::Constant(4, v);
  m.known.sensor_dropped = {false};
  return m;
}

TEST(PseudoDiff, FollowsARampExactly) {
  PseudoDiffEstimator est;
  est.reset(State(2));
  const double Ts = 0.01, slope = 0.37;
  State s;
  for (int k = 0; k <= 200; ++k) s = est.update(k * Ts, Eigen::VectorXd(), AllEqual(slope * k * Ts), State());
  // Tustin's map keeps the steady-state ramp response of s / (T s + 1): the slope itself.
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(s.qd(i), slope, 1e-9);
  EXPECT_DOUBLE_EQ(s.q(0), slope * 200 * Ts);  // q̂ is the measurement
}

// Amplitude of the steady-state response to sin(ω t) sampled at Ts, against |G(iω)| = ω / √(1 + (ωT)²).
double Gain(double f_hz, double Ts, double cutoff_hz) {
  PseudoDiffOptions o;
  o.cutoff_hz = cutoff_hz;
  PseudoDiffEstimator est(o);
  est.reset(State(2));
  const double w = 2. * M_PI * f_hz;
  const int settle = static_cast<int>(20. / (cutoff_hz * Ts)) + static_cast<int>(2. / (f_hz * Ts));
  const int periods = static_cast<int>(3. / (f_hz * Ts));
  double peak = 0.;
  for (int k = 0; k < settle + periods; ++k) {
    const State s = est.update(k * Ts, Eigen::VectorXd(), AllEqual(std::sin(w * k * Ts)), State());
    if (k >= settle) peak = std::max(peak, std::abs(s.qd(2)));
  }
  return peak;
}

TEST(PseudoDiff, MatchesTheContinuousFilter) {
  const double fc = 10., T = 1. / (2. * M_PI * fc);
  for (double f : {0.5, 2., 10., 30.}) {
    const double w = 2. * M_PI * f, expected = w / std::sqrt(1. + w * w * T * T);
    const double g = Gain(f, 1e-4, fc);
    EXPECT_NEAR(g / expected, 1., 5e-3) << "f = " << f << " Hz: gain " << g << ", continuous " << expected;
  }
  // At the cut-off the gain is ω_c / √2; well below it the filter is a differentiator.
  EXPECT_NEAR(Gain(10., 1e-4, fc), 2. * M_PI * 10. / std::sqrt(2.), 0.5);
  EXPECT_NEAR(Gain(0.2, 1e-3, fc) / (2. * M_PI * 0.2), 1., 1e-3);
}

TEST(PseudoDiff, HoldsAnUnmeasuredJointAndItsRateDecays) {
  PseudoDiffEstimator est;
  est.reset(State(2));
  const double Ts = 0.01;
  for (int k = 0; k <= 50; ++k) est.update(k * Ts, Eigen::VectorXd(), AllEqual(0.5 * k * Ts), State());
  Measurement lost = AllEqual(99.);  // the φ_1 entry is meaningless once unmeasured
  lost.known.sensor_dropped = {true};
  State s;
  for (int k = 51; k <= 150; ++k) s = est.update(k * Ts, Eigen::VectorXd(), lost, State());
  EXPECT_NEAR(s.q(3), 0.5 * 50 * Ts, 1e-12);  // φ̂_1 held at its last measurement
  EXPECT_LT(std::abs(s.qd(3)), 1e-6);         // and its rate gone
  EXPECT_DOUBLE_EQ(s.q(0), 99.);              // the measured components follow the measurement
}

TEST(PseudoDiff, ScenarioKeysAreValidated) {
  nlohmann::json j = {{"robot", {{"n", 4}}}, {"estimator", {{"type", "pseudo_diff"}, {"cutoff_hz", 5.}}}};
  const Scenario s = ParseScenario(j, "pd.json");
  EXPECT_EQ(s.estimator, EstimatorKind::kPseudoDiff);
  EXPECT_DOUBLE_EQ(s.pseudo_diff.cutoff_hz, 5.);
  EXPECT_EQ(std::string(ToString(s.estimator)), "pseudo_diff");
  for (const nlohmann::json& bad :
       {nlohmann::json{{"estimator", {{"type", "pseudo_diff"}, {"cutoff_hz", 0.}}}},
        nlohmann::json{{"estimator", {{"type", "pseudo_diff"}, {"cutoff_hz", "fast"}}}},
        nlohmann::json{{"estimator", {{"type", "ekf"}, {"cutoff_hz", 10.}}}},
        nlohmann::json{{"estimator", {{"type", "pseudo_diff"}, {"sigma_meas", 0.1}}}}}) {
    try {
      ParseScenario(bad, "pd.json");
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const std::exception& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("pd.json"), std::string::npos) << m;
      EXPECT_NE(m.find("estimator."), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace snakesim
