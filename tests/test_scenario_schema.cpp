// The scenario keys of the controller, its gains, the references and the paper's figures: every registered
// scenario parses, good values arrive in the Scenario, and each bad value or unknown key is an error naming
// the file and the key.
#include <gtest/gtest.h>

#include <cmath>

#include "io/scenario_file.h"

namespace snakesim {
namespace {

using nlohmann::json;

const char* kFile = "tests/schema.json";

json Base() {
  return json::parse(R"({
    "controller": {"type": "cost_descent"},
    "reference": {"type": "right_turn"}
  })");
}

// Parsing `patch` merged into Base() must fail with a message naming the file and every string in `names`.
void ExpectError(const json& patch, const std::vector<std::string>& names) {
  json j = Base();
  j.merge_patch(patch);
  try {
    ParseScenario(j, kFile);
    ADD_FAILURE() << "accepted: " << patch.dump();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(kFile), std::string::npos) << msg;
    for (const std::string& n : names)
      EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
  }
}

TEST(ScenarioSchema, EveryRegisteredScenarioParses) {
  const std::vector<std::string> names = ListScenarios();
  for (const char* want :
       {"default", "paper/case1_right_turn", "paper/case1_sine", "paper/case2_right_turn", "paper/case2_sine",
        "paper/case1_initial_error_right_turn", "paper/case1_initial_error_sine"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  for (const std::string& n : names) {
    EXPECT_NO_THROW({
      const Scenario s = LoadScenario(ResolveScenarioPath(n));
      EXPECT_FALSE(s.description.empty()) << n;
    }) << n;
  }
  EXPECT_EQ(LoadScenario(ResolveScenarioPath("default")).name, "default");
  EXPECT_EQ(LoadScenario(ResolveScenarioPath("default")).controller, ControllerKind::kCostDescent);
}

TEST(ScenarioSchema, PaperCasesAreWhatTheirNamesSay) {
  for (const char* name :
       {"case1_right_turn", "case1_sine", "case2_right_turn", "case2_sine", "case1_initial_error_right_turn",
        "case1_initial_error_sine", "case3_right_turn", "case3_sine", "case1_right_turn_truth",
        "case1_sine_truth", "case2_right_turn_truth", "case2_sine_truth",
        "case1_initial_error_right_turn_truth", "case1_initial_error_sine_truth"}) {
    const Scenario s = LoadScenario(ResolveScenarioPath(name));
    const std::string n = name;
    SCOPED_TRACE(n);
    EXPECT_EQ(s.name, n);
    EXPECT_EQ(s.controller, ControllerKind::kCostDescent);
    EXPECT_EQ(s.plant.type, PlantType::kBox2d);
    // The paper's runs: EKF with its noise (Sec. V); the _truth variants: true state, no noise.
    const bool truth = n.find("_truth") != std::string::npos;
    EXPECT_EQ(s.estimator, truth ? EstimatorKind::kTruth : EstimatorKind::kEkf);
    EXPECT_EQ(s.noise.torque_sigma, truth ? 0. : 1e-3);
    EXPECT_EQ(s.noise.measurement_sigma, truth ? 0. : 1e-2);
    // Case 3: the plant on Table II, the controller's (and EKF's) model on Table I.
    const bool case3 = n.rfind("case3", 0) == 0;
    EXPECT_EQ(s.plant_friction.c_n, case3 ? 8.0 : 10.0);
    EXPECT_EQ(s.plant_friction.mu_n, case3 ? 0.15 : 0.);
    EXPECT_EQ(s.controller_friction.c_n, 10.0);
    EXPECT_EQ(s.controller_friction.mu_n, 0.);
    EXPECT_FALSE(s.paper.empty());
    const bool sine = n.find("sine") != std::string::npos,
               eq18 = n.find("initial_error") != std::string::npos;
    EXPECT_EQ(s.reference.kind, sine ? ReferenceKind::kSine : ReferenceKind::kRightTurn);
    EXPECT_GE(s.duration, sine ? 150. : 100.);
    if (!sine) {
      EXPECT_EQ(s.reference.turn_time, 50.);
    }
    if (sine) {
      EXPECT_EQ(s.reference.vx, 0.05);
    }
    if (n.rfind("case2", 0) == 0 || case3) {
      ASSERT_EQ(s.failures.size(), 1u);
      EXPECT_EQ(s.failures[0].joint, 4);  // joint 5
      EXPECT_EQ(s.failures[0].at, 0.);
    } else {
      EXPECT_TRUE(s.failures.empty());
    }
    // θ_h(0) = α in the paper's sense, π + α here; eq. 18 adds π/3 and moves the head by [2l, 12l].
    EXPECT_NEAR(s.initial.theta_1, M_PI + M_PI / 6. + (eq18 ? M_PI / 3. : 0.), 1e-12);
    EXPECT_NEAR(s.initial.x_h, eq18 ? 0.12 : 0., 1e-12);
    EXPECT_NEAR(s.initial.y_h, eq18 ? 0.72 : 0., 1e-12);
    EXPECT_TRUE(s.reference.origin.isZero() || !s.reference.origin.allFinite());
  }
}

TEST(ScenarioSchema, GoodValuesArrive) {
  json j = json::parse(R"({
    "robot": {"n": 4},
    "controller": {"type": "cost_descent", "period": 0.004,
                   "gains": {"K_w1": [1, 2, 3], "K_w2": [4, 5, 6], "K_phi": [7, 8, 9], "torque_limit": 2.5},
                   "serpenoid": {"alpha": 0.3, "v": 1.5, "T": 1.0}},
    "reference": {"type": "sine_sec6", "vx": 0.12, "L": 0.9, "origin": [1, -2]},
    "paper": {"max_err_x": 0.27, "mean_err_theta": 0.06}
  })");
  const Scenario s = ParseScenario(j, kFile);
  EXPECT_EQ(s.gains.K_w1, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s.gains.K_w2, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(s.gains.K_phi, Eigen::Vector3d(7, 8, 9));
  EXPECT_EQ(s.gains.torque_limit, 2.5);
  EXPECT_EQ(s.control_period, 0.004);
  EXPECT_EQ(s.gains.serpenoid.alpha, 0.3);
  EXPECT_EQ(s.serpenoid().v, 1.5);
  EXPECT_EQ(s.reference.kind, ReferenceKind::kSineSec6);
  EXPECT_EQ(s.reference.vx, 0.12);
  EXPECT_EQ(s.reference.L, 0.9);
  EXPECT_TRUE(std::isnan(s.reference.b));
  EXPECT_EQ(s.reference.origin, Eigen::Vector2d(1, -2));
  ASSERT_EQ(s.paper.size(), 2u);
  EXPECT_EQ(s.paper[0].first, "max_err_x");

  json c = json::parse(R"({"reference": {"type": "circle", "radius": 2, "speed": 0.05, "direction": "right",
                                         "heading": 1.0}})");
  const Scenario sc = ParseScenario(c, kFile);
  EXPECT_EQ(sc.reference.kind, ReferenceKind::kCircle);
  EXPECT_EQ(sc.reference.direction, -1);
  EXPECT_EQ(sc.reference.heading, 1.0);
  json o = json::parse(R"({"reference": {"type": "operator", "speed": 0.05, "turn_rate": -0.1}})");
  EXPECT_EQ(ParseScenario(o, kFile).reference.turn_rate, -0.1);
  json sine = json::parse(R"({"reference": {"type": "sine"}})");
  EXPECT_EQ(ParseScenario(sine, kFile).reference.vx, 0.05);  // eq. 17's default
  json sec6 = json::parse(R"({"reference": {"type": "sine_sec6"}})");
  EXPECT_EQ(ParseScenario(sec6, kFile).reference.vx, 0.15);  // eq. 21's
}

TEST(ScenarioSchema, BadControllerKeysNameFileAndKey) {
  ExpectError({{"controller", {{"type", "pid"}}}}, {"controller.type", "\"pid\"", "cost_descent"});
  ExpectError({{"controller", {{"gains", {{"K_w1", {1, 2}}}}}}}, {"controller.gains.K_w1", "3 numbers"});
  ExpectError({{"controller", {{"gains", {{"K_w2", {1, -2, 3}}}}}}}, {"controller.gains.K_w2[1]", "-2"});
  ExpectError({{"controller", {{"gains", {{"K_phi", {1, 2, 3}}}}}}}, {"controller.gains.K_phi", "9 numbers"});
  ExpectError({{"controller", {{"gains", {{"K_w1", "big"}}}}}}, {"controller.gains.K_w1", "array"});
  ExpectError({{"controller", {{"gains", {{"torque_limit", 0}}}}}}, {"controller.gains.torque_limit", "> 0"});
  ExpectError({{"controller", {{"gains", {{"K_w3", {1, 2, 3}}}}}}}, {"controller.gains.K_w3", "K_w1"});
  ExpectError({{"controller", {{"type", "gait"}, {"gains", json::object()}}}},
              {"controller.gains", "cost_descent"});
  ExpectError({{"controller", {{"gait", {{"kp", 1}}}}}}, {"controller.gait", "'gait'"});
  ExpectError({{"controller", {{"period", 0.0015}}}}, {"controller.period", "multiple"});
  ExpectError({{"controller", {{"period", -1}}}}, {"controller.period", "-1"});
  ExpectError({{"controller", {{"serpenoid", {{"alpha", 4}}}}}}, {"controller.serpenoid.alpha", "4"});
}

TEST(ScenarioSchema, BadReferenceKeysNameFileAndKey) {
  ExpectError({{"reference", {{"type", "zigzag"}}}}, {"reference.type", "zigzag", "right_turn", "operator"});
  ExpectError({{"reference", {{"type", "sine"}, {"vx", 0}}}}, {"reference.vx", "> 0"});
  ExpectError({{"reference", {{"type", "sine"}, {"vx", "fast"}}}}, {"reference.vx", "number"});
  ExpectError({{"reference", {{"type", "sine_sec6"}, {"vx", -0.1}}}}, {"reference.vx"});
  ExpectError({{"reference", {{"vx", 0.05}}}}, {"reference.vx"});  // right_turn has no vx
  ExpectError({{"reference", {{"heading", 1}}}}, {"reference.heading"});
  ExpectError({{"reference", {{"turn_time", -5}}}}, {"reference.turn_time", "-5"});
  ExpectError({{"reference", {{"origin", {1, 2, 3}}}}}, {"reference.origin", "[x, y]"});
  ExpectError({{"reference", {{"type", "circle"}, {"radius", 0}}}}, {"reference.radius", "> 0"});
  ExpectError({{"reference", {{"type", "circle"}, {"direction", "up"}}}},
              {"reference.direction", "left, right"});
  ExpectError({{"reference", {{"type", "operator"}, {"turn_rat", 0.1}}}},
              {"reference.turn_rat", "reference.turn_rate"});
  ExpectError({{"reference", {{"type", "straight"}, {"radius", 1}}}}, {"reference.radius"});
}

TEST(ScenarioSchema, BadPaperFiguresNameFileAndKey) {
  ExpectError({{"paper", {{"max_err_xx", 0.2}}}}, {"paper.max_err_xx", "paper.max_err_x"});
  ExpectError({{"paper", {{"max_err_x", "0.2"}}}}, {"paper.max_err_x", "number"});
  ExpectError({{"paper", 3}}, {"paper", "object"});
}

}  // namespace
}  // namespace snakesim
