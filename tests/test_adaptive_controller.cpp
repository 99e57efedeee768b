// The failure-aware cost-descent controller (sim/cost_descent_adaptive_controller.h): bit for bit the
// paper's controller while no joint has failed (whole closed-loop runs with the EKF and noise, and single
// calls at random states), its gains re-weighted once one has, tracking in Case 2 (joint 5 free), and its
// scenario keys.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "io/scenario_file.h"
#include "sim/cost_descent_adaptive_controller.h"
#include "sim/cost_descent_controller.h"
#include "sim/factories.h"
#include "sim/metrics.h"
#include "sim/simulation.h"

namespace snakesim {
namespace {

using nlohmann::json;

Scenario AdaptiveCase(const std::string& name, ControllerKind kind) {
  Scenario s = LoadScenario(ResolveScenarioPath(name));
  s.controller = kind;
  return s;
}

TEST(AdaptiveController, EqualsThePapersControllerBitForBitWithoutFailures) {
  for (const char* name : {"case1_right_turn", "case1_sine_truth"}) {
    Simulation paper(AdaptiveCase(name, ControllerKind::kCostDescent));
    Simulation adaptive(AdaptiveCase(name, ControllerKind::kCostDescentAdaptive));
    ASSERT_EQ(adaptive.controller().name(), "cost_descent_adaptive");
    for (int k = 0; k < 3000; ++k) {  // 3 s
      ASSERT_TRUE(paper.step());
      ASSERT_TRUE(adaptive.step());
      const TraceRow &a = paper.last_row(), &b = adaptive.last_row();
      ASSERT_EQ(a.tau_cmd, b.tau_cmd) << name << ", step " << k;
      ASSERT_EQ(a.V, b.V) << name << ", step " << k;
      ASSERT_EQ(a.x.q, b.x.q) << name << ", step " << k;
    }
  }
  // Single calls at random states, with an all-false mask and an empty one.
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0., 1.);
  RobotParams rp;
  CostDescentController paper(rp, FrictionParams{});
  CostDescentAdaptiveController adaptive(rp, FrictionParams{});
  for (int trial = 0; trial < 20; ++trial) {
    State x(rp.n);
    for (int i = 0; i < rp.n + 2; ++i) {
      x.q(i) = 0.5 * g(rng);
      x.qd(i) = 0.3 * g(rng);
    }
    RefSample ref;
    ref.w = Eigen::Vector3d(g(rng), g(rng), g(rng));
    ref.wd = Eigen::Vector3d(0.1 * g(rng), 0.1 * g(rng), 0.);
    const JointMask mask = trial % 2 ? JointMask(rp.n - 1, false) : JointMask{};
    const double t = 0.37 * trial;
    const Eigen::VectorXd a = paper.compute(t, x, ref, KnownFaults::FreeJoints(mask)).tau;
    const Eigen::VectorXd b = adaptive.compute(t, x, ref, KnownFaults::FreeJoints(mask)).tau;
    EXPECT_EQ(a, b) << "trial " << trial;
  }
}

TEST(AdaptiveController, ReweightsOnceAJointHasFailedAndBackWhenRepaired) {
  RobotParams rp;
  AdaptiveOptions o;
  o.neighbour_phi_weight = 1.5;
  o.amplitude_exponent = 0.5;
  CostDescentAdaptiveController c(rp, FrictionParams{}, ControllerGains::Paper(), o);
  JointMask failed(rp.n - 1, false);
  failed[4] = true;  // joint 5
  const ControllerGains g = c.AdaptedGains(failed);
  const Eigen::VectorXd k = ControllerGains::Paper().K_phi_for(rp.n);
  ASSERT_EQ(g.K_phi.size(), rp.n - 1);
  EXPECT_EQ(g.K_phi(4), 0.);
  EXPECT_EQ(g.K_phi(3), 1.5 * k(3));
  EXPECT_EQ(g.K_phi(5), 1.5 * k(5));
  EXPECT_EQ(g.K_phi(0), k(0));
  EXPECT_DOUBLE_EQ(g.serpenoid.alpha, M_PI / 6. * std::sqrt(9. / 8.));
  EXPECT_EQ(g.K_w1, ControllerGains::Paper().K_w1);
  // compute() switches to them, and back to the base gains without failures.
  State x(rp.n);
  x.q(3) = 0.2;
  c.compute(0., x, RefSample{}, KnownFaults::FreeJoints(failed));
  EXPECT_EQ(c.active_gains().K_phi, g.K_phi);
  c.compute(0.001, x, RefSample{}, KnownFaults::FreeJoints(JointMask(rp.n - 1, false)));
  EXPECT_EQ(c.active_gains().K_phi.size(), 0);
  EXPECT_EQ(c.active_gains().serpenoid.alpha, M_PI / 6.);
  // The failed joint's torque is zero.
  EXPECT_EQ(c.compute(0.002, x, RefSample{}, KnownFaults::FreeJoints(failed)).tau(4), 0.);
}

TEST(AdaptiveController, TracksCase2WithJoint5Failed) {
  // The paper's Case 2 (Box2D, EKF, the paper's noise, joint 5 free from t = 0), 100 s.
  for (ControllerKind kind : {ControllerKind::kCostDescent, ControllerKind::kCostDescentAdaptive}) {
    const Scenario s = AdaptiveCase("case2_right_turn", kind);
    Simulation sim(s);
    MetricsAccumulator acc;
    while (sim.time() < s.duration - 1e-9 && sim.step()) acc.add(sim.last_row());
    const Metrics m = acc.finish(sim);
    std::printf("case2_right_turn %s: mean_err_pos %.4f m, max_err_pos %.4f m, mean_err_theta %.4f rad\n",
                ToString(kind), m.get("mean_err_pos"), m.get("max_err_pos"), m.get("mean_err_theta"));
    EXPECT_FALSE(sim.diverged()) << sim.divergence_message();
    // Measured (seed 1): the paper's 0.138 m, the adaptive one 0.261 m (docs/reproduction/controllers.md:
    // on this case its re-weighting does not help). The paper's stays under the atlas's `tracked` threshold
    // (0.15 m); the adaptive one must stay bounded on the paper's scale (its max errors are ~0.4 m).
    EXPECT_LT(m.get("mean_err_pos"), kind == ControllerKind::kCostDescent ? 0.15 : 0.35) << ToString(kind);
    EXPECT_LT(m.get("mean_err_theta"), 0.2) << ToString(kind);
    EXPECT_LT(m.get("max_err_pos"), 1.5) << ToString(kind);
  }
}

void AdaptiveExpectError(const json& controller, const std::vector<std::string>& names) {
  json j = {{"controller", controller}, {"reference", {{"type", "right_turn"}}}};
  try {
    ParseScenario(j, "tests/adaptive.json");
    ADD_FAILURE() << "accepted: " << controller.dump();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("tests/adaptive.json"), std::string::npos) << msg;
    for (const std::string& n : names)
      EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
  }
}

TEST(AdaptiveController, ScenarioKeys) {
  const Scenario d =
      ParseScenario(json{{"controller", {{"type", "cost_descent_adaptive"}}}}, "tests/adaptive.json");
  EXPECT_EQ(d.controller, ControllerKind::kCostDescentAdaptive);
  EXPECT_STREQ(ToString(d.controller), "cost_descent_adaptive");
  EXPECT_EQ(MakeController(d)->name(), "cost_descent_adaptive");
  EXPECT_EQ(d.adaptive.failed_phi_weight, AdaptiveOptions{}.failed_phi_weight);

  const Scenario s = ParseScenario(json{{"controller",
                                         {{"type", "cost_descent_adaptive"},
                                          {"gains", {{"K_w1", {1., 2., 3.}}}},
                                          {"adaptive",
                                           {{"failed_phi_weight", 0.5},
                                            {"neighbour_phi_weight", 2.},
                                            {"amplitude_exponent", 1.},
                                            {"max_alpha", 0.8}}}}}},
                                   "tests/adaptive.json");
  EXPECT_EQ(s.gains.K_w1, Eigen::Vector3d(1., 2., 3.));
  EXPECT_EQ(s.adaptive.failed_phi_weight, 0.5);
  EXPECT_EQ(s.adaptive.neighbour_phi_weight, 2.);
  EXPECT_EQ(s.adaptive.amplitude_exponent, 1.);
  EXPECT_EQ(s.adaptive.max_alpha, 0.8);

  const json t = "cost_descent_adaptive";
  AdaptiveExpectError({{"type", t}, {"adaptive", {{"failed_phi_weight", -1}}}},
                      {"controller.adaptive.failed_phi_weight", "-1"});
  AdaptiveExpectError({{"type", t}, {"adaptive", {{"amplitude_exponent", 3}}}},
                      {"controller.adaptive.amplitude_exponent", "3"});
  AdaptiveExpectError({{"type", t}, {"adaptive", {{"max_alpha", 0}}}}, {"controller.adaptive.max_alpha"});
  AdaptiveExpectError({{"type", t}, {"adaptive", {{"weight", 1}}}}, {"controller.adaptive.weight"});
  AdaptiveExpectError({{"type", t}, {"gains", {{"K_phi", {1, 2}}}}}, {"controller.gains.K_phi", "9 numbers"});
  AdaptiveExpectError({{"type", "cost_descent"}, {"adaptive", json::object()}},
                      {"controller.adaptive", "cost_descent_adaptive"});
  AdaptiveExpectError({{"type", "los_path_following"}, {"adaptive", json::object()}},
                      {"controller.adaptive", "cost_descent_adaptive"});
}

}  // namespace
}  // namespace snakesim
