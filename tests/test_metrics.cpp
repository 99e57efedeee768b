// Metrics (sim/metrics.h) on hand-made rows: maxima, wrapped heading errors, rectangle-rule means and
// e_p, e_o of paper eqs. 19-20, failed_joints; and the keys every run reports.
#include <gtest/gtest.h>

#include "batch/run.h"
#include "io/metrics_json.h"
#include "sim/metrics.h"

namespace snakesim {
namespace {

TraceRow TraceRowAt(double t, double x, double y, double th, double xr, double yr, double thr,
                    double tau_norm) {
  TraceRow r;
  r.t = t;
  r.x = State(3);
  r.x.q << x, y, th, 0.2, -0.7;
  r.ref.w << xr, yr, thr;
  r.tau_norm = tau_norm;
  r.failed = JointMask(2, false);
  return r;
}

TEST(Metrics, ErrorsMeansAndPaperIntegrals) {
  MetricsAccumulator acc;
  const double dt = 0.5;
  // 40 rows over [0, 20): head moves along −x at 0.1 m/s, 0.3 m behind in x, 0.4 m off in y (|e_p| = 0.5),
  // heading θ = θʳ + 2π − 0.1 (a wrapped error of 0.1), except a 0.2 rad error at t = 12 s.
  for (int k = 0; k < 40; ++k) {
    const double t = k * dt, xr = -0.1 * t;
    const double eth = k == 24 ? 0.2 : -0.1;
    acc.add(TraceRowAt(t, xr + 0.3, 0.4, M_PI + 2. * M_PI + eth, xr, 0., M_PI, k == 3 ? 2.5 : 1.));
  }
  State xf(3);
  xf.q(0) = -0.1 * 20. + 0.3;  // L = |x_h(t_f) − x_h(0)| = 2
  const Metrics m = acc.finish(20., xf, 40, false, "");
  EXPECT_DOUBLE_EQ(m.get("max_err_x"), 0.3);
  EXPECT_DOUBLE_EQ(m.get("max_err_y"), 0.4);
  EXPECT_NEAR(m.get("max_err_theta"), 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(m.get("t_max_err_theta"), 12.);
  EXPECT_NEAR(m.get("max_err_theta_after_10s"), 0.2, 1e-12);
  // Rectangle rule: 39 rows of 0.1 and one of 0.2, each over 0.5 s.
  const double int_th = 0.5 * (39 * 0.1 + 0.2);
  EXPECT_NEAR(m.get("mean_err_theta"), int_th / 20., 1e-12);
  EXPECT_NEAR(m.get("mean_err_pos"), 0.5, 1e-12);
  EXPECT_NEAR(m.get("mean_err_x"), 0.3, 1e-12);
  EXPECT_NEAR(m.get("L"), 2., 1e-12);
  EXPECT_NEAR(m.get("e_p"), 0.5 * 20. / 2., 1e-12);  // (1/L) ∫ ‖e_p‖ dt, eq. 19
  EXPECT_NEAR(m.get("e_o"), int_th / 2., 1e-12);     // (1/L) ∫ |e_θ| dt, eq. 20
  EXPECT_NEAR(m.get("final_err_pos"), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(m.get("max_tau_norm"), 2.5);
  EXPECT_DOUBLE_EQ(m.get("max_abs_phi"), 0.7);
  EXPECT_TRUE(m.failed_joints.empty());
  EXPECT_FALSE(m.diverged);
}

TEST(Metrics, MaxHeadingErrorAfterTenSecondsIgnoresTheStart) {
  MetricsAccumulator acc;
  acc.add(TraceRowAt(0., 0., 0., 1.0, 0., 0., 0., 0.));  // 1 rad at t = 0
  acc.add(TraceRowAt(10., 0., 0., 0.1, 0., 0., 0., 0.));
  acc.add(TraceRowAt(11., 0., 0., -0.3, 0., 0., 0., 0.));
  const Metrics m = acc.finish(12., State(3), 3, false, "");
  EXPECT_DOUBLE_EQ(m.get("max_err_theta"), 1.);
  EXPECT_DOUBLE_EQ(m.get("t_max_err_theta"), 0.);
  EXPECT_DOUBLE_EQ(m.get("max_err_theta_after_10s"), 0.3);
}

TEST(Metrics, FailedJointsAreOneBasedAndCumulative) {
  MetricsAccumulator acc;
  TraceRow r = TraceRowAt(0., 0., 0., 0., 0., 0., 0., 0.);
  r.failed = JointMask{false, true};
  acc.add(r);
  r.t = 1.;
  r.failed = JointMask{false, false};
  acc.add(r);
  const Metrics m = acc.finish(2., State(3), 2, false, "");
  EXPECT_EQ(m.failed_joints, std::vector<int>{2});
}

TEST(Metrics, EveryRunReportsTheDocumentedKeys) {
  Scenario s;
  s.controller = ControllerKind::kCostDescent;
  s.plant.type = PlantType::kModel;
  s.duration = 0.01;
  const RunResult r = RunScenario(s);
  std::vector<std::string> keys;
  for (const auto& kv : r.metrics.values) keys.push_back(kv.first);
  EXPECT_EQ(keys, MetricNames());
  for (const char* k : {"max_err_x", "max_err_y", "max_err_theta", "t_max_err_theta", "mean_err_theta",
                        "max_err_theta_after_10s", "mean_err_pos", "e_p", "e_o", "max_tau_norm",
                        "max_abs_phi", "final_err_pos"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
  const std::string json = MetricsJson(r.metrics, s);
  EXPECT_NE(json.find("\"diverged\": false"), std::string::npos);
  EXPECT_NE(json.find("\"failed_joints\": []"), std::string::npos);
}

}  // namespace
}  // namespace snakesim
