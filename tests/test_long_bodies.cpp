// Long bodies on Box2D (issue 14, docs/model.md "Long bodies on Box2D"): the paper's right turn with the true
// state (case1_right_turn_truth, Table I links, the default K_φ) at n = 50, 100 s, on Box2D with the solver
// rule against the model plant: no divergence, and max e_x, max e_y and mean e_θ within 20 %; n = 100 and 200
// over the turn's first seconds (their whole 100 s take minutes per run and are measured in docs/model.md).
// Left out of the sanitizer run.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "io/scenario_file.h"
#include "sim/box2d_plant.h"
#include "sim/metrics.h"
#include "sim/simulation.h"

namespace snakesim {
namespace {

Metrics LongBodyTurnMetrics(int n, PlantType plant, double duration = 0.) {
  Scenario s =
      LoadScenario(std::string(SNAKESIM_SOURCE_DIR) + "/assets/scenarios/paper/case1_right_turn_truth.json");
  s.robot.n = n;
  if (duration > 0.) s.duration = duration;
  s.gains.K_phi = Eigen::VectorXd();  // the default diag(10, 20, …, 20) for n − 1 joints
  s.plant.type = plant;
  Simulation sim(s);
  MetricsAccumulator acc;
  while (sim.time() < s.duration - 1e-9 && sim.step()) acc.add(sim.last_row());
  EXPECT_FALSE(sim.diverged()) << ToString(plant) << ", n = " << n << ": " << sim.divergence_message();
  return acc.finish(sim);
}

TEST(LongBodies, RightTurnAtFiftyLinksOnBox2dMatchesTheModelPlant) {
  const int n = 50;
  EXPECT_EQ(Box2dSolverRule(Box2dOptions{}, n, 1e-3).substeps, 4);
  const Metrics box2d = LongBodyTurnMetrics(n, PlantType::kBox2d);
  const Metrics model = LongBodyTurnMetrics(n, PlantType::kModel);
  for (const char* key : {"max_err_x", "max_err_y", "mean_err_theta"}) {
    const double b = box2d.get(key), m = model.get(key);
    std::cout << key << ": Box2D " << b << ", model plant " << m << " (" << 100. * (b / m - 1.) << " %)\n";
    EXPECT_LE(std::abs(b - m), 0.2 * m) << key;
  }
  EXPECT_EQ(box2d.get("duration"), 100.);
}

// n = 100 and 200: the first LongBodyTurnSeconds of the same turn (where the old solver settings diverged,
// within 0.4 s), with the same 20 % agreement on that stretch; the whole 100 s is measured in docs/model.md.
void ExpectLongBodyTurnAgrees(int n, double seconds) {
  const Metrics box2d = LongBodyTurnMetrics(n, PlantType::kBox2d, seconds);
  const Metrics model = LongBodyTurnMetrics(n, PlantType::kModel, seconds);
  for (const char* key : {"max_err_x", "max_err_y", "mean_err_theta"}) {
    const double b = box2d.get(key), m = model.get(key);
    std::cout << "n = " << n << ", " << seconds << " s, " << key << ": Box2D " << b << ", model plant " << m
              << " (" << 100. * (b / m - 1.) << " %)\n";
    EXPECT_LE(std::abs(b - m), 0.2 * m) << "n = " << n << ", " << key;
  }
  EXPECT_EQ(box2d.get("duration"), seconds);
}

TEST(LongBodies, RightTurnAtOneHundredLinksHoldsOnBox2d) { ExpectLongBodyTurnAgrees(100, 20.); }

TEST(LongBodies, RightTurnAtTwoHundredLinksHoldsOnBox2d) { ExpectLongBodyTurnAgrees(200, 5.); }

TEST(LongBodies, SolverRuleGrowsWithTheSquareAboveOneHundredLinks) {
  const Box2dOptions o;
  EXPECT_EQ(Box2dSolverRule(o, 10, 1e-3).substeps, 1);
  EXPECT_EQ(Box2dSolverRule(o, 25, 1e-3).substeps, 1);
  EXPECT_EQ(Box2dSolverRule(o, 100, 1e-3).substeps, 8);
  EXPECT_EQ(Box2dSolverRule(o, 200, 1e-3).substeps, 32);
  EXPECT_EQ(Box2dSolverRule(o, 200, 2e-3).substeps, 64);
  Box2dOptions fixed;
  fixed.substeps = 3;
  EXPECT_EQ(Box2dSolverRule(fixed, 200, 1e-3).substeps, 3);
}

}  // namespace
}  // namespace snakesim
