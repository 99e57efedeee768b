// Closed-loop runs of the paper's scenarios with the true state (the _truth variants), on both plants (100 s
// each; the EKF runs with noise are in tests/test_estimation.cpp):
//   Case 1 and Case 2 right turn track within 2× the paper's errors (the figures are in each scenario file's
//   "paper" object) with bounded torque; the Section VI scenario tracks its sine on the Box2D plant with
//   servo actuation and the pseudo-differentiated q̇.
#include <gtest/gtest.h>

#include "batch/run.h"
#include "io/scenario_file.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::PaperFigure;

struct Case {
  const char* scenario;
  PlantType plant;
};

class PaperRightTurn : public ::testing::TestWithParam<Case> {};

TEST_P(PaperRightTurn, TracksWithinTwiceThePaperErrors) {
  Scenario s = LoadScenario(std::string(SNAKESIM_SOURCE_DIR) + "/assets/scenarios/paper/" +
                            GetParam().scenario + ".json");
  s.plant.type = GetParam().plant;
  ASSERT_GE(s.duration, 100.);
  // ‖τ‖ away from the two transients: the start (initial heading error α) and the jump of the reference
  // at t = 50 s, where the torque spikes for a few control steps (model.md).
  double tau_steady = 0.;
  RunOptions opt;
  opt.on_step = [&tau_steady](const Simulation& sim) {
    const TraceRow& r = sim.last_row();
    if (r.t >= 1. && !(r.t >= 50. && r.t < 51.)) tau_steady = std::max(tau_steady, r.tau_norm);
    return true;
  };
  const RunResult r = RunScenario(s, opt);
  const Metrics& m = r.metrics;
  ASSERT_FALSE(m.diverged) << m.divergence;
  EXPECT_LE(m.get("max_err_x"), 2. * PaperFigure(s, "max_err_x"));
  EXPECT_LE(m.get("max_err_y"), 2. * PaperFigure(s, "max_err_y"));
  EXPECT_LE(m.get("mean_err_theta"), 2. * PaperFigure(s, "mean_err_theta"));
  // The largest heading error is the reference's π/2 jump at t = 50 s, as in the paper.
  EXPECT_NEAR(m.get("t_max_err_theta"), 50., 0.1);
  EXPECT_LT(m.get("max_err_theta"), 2. * PaperFigure(s, "max_err_theta"));
  // ‖τ‖ bounded: the paper's "never exceeded 3" holds away from the transients, and the spikes stay finite.
  EXPECT_LE(tau_steady, 3.);
  EXPECT_LE(m.get("max_tau_norm"), 10.);
  // The head got to the end of the second leg, (−5, 5).
  EXPECT_LT(m.get("final_err_pos"), 0.5);
  std::cout << "  " << SummaryLine(m, s, r.wall_seconds) << "\n";
}

INSTANTIATE_TEST_SUITE_P(Cases, PaperRightTurn,
                         ::testing::Values(Case{"case1_right_turn_truth", PlantType::kBox2d},
                                           Case{"case1_right_turn_truth", PlantType::kModel},
                                           Case{"case2_right_turn_truth", PlantType::kBox2d},
                                           Case{"case2_right_turn_truth", PlantType::kModel}),
                         [](const auto& info) {
                           return std::string(info.param.scenario) + "_" + ToString(info.param.plant);
                         });

// Paper Sec. VI: n = 8 robot of the physics-engine check, centre of mass 2 cm ahead of the link centre in the
// plant only, servo joints capped at 6 N m, 10 ms control, pseudo-differentiated q̇, eq. 21 at v_x = 0.15.
TEST(Section6, TracksTheSineOnTheBox2dPlantWithServos) {
  const Scenario s =
      LoadScenario(std::string(SNAKESIM_SOURCE_DIR) + "/assets/scenarios/paper/section6_physics_engine.json");
  ASSERT_EQ(s.robot.n, 8);
  ASSERT_EQ(s.plant.actuation, Actuation::kServo);
  ASSERT_EQ(s.estimator, EstimatorKind::kPseudoDiff);
  ASSERT_GT(s.robot.com_offset, 0.);
  ASSERT_EQ(s.reference.kind, ReferenceKind::kSineSec6);
  double max_cmd = 0., max_applied = 0., sum_diff = 0.;
  long rows = 0;
  RunOptions opt;
  opt.on_step = [&](const Simulation& sim) {
    const TraceRow& r = sim.last_row();
    max_cmd = std::max(max_cmd, r.tau_cmd.cwiseAbs().maxCoeff());
    max_applied = std::max(max_applied, r.tau.cwiseAbs().maxCoeff());
    sum_diff += (r.tau - r.tau_cmd).cwiseAbs().sum();
    ++rows;
    return true;
  };
  const RunResult res = RunScenario(s, opt);
  EXPECT_FALSE(res.metrics.diverged) << res.metrics.divergence;
  EXPECT_NEAR(res.metrics.get("duration"), s.duration, 1e-9);
  EXPECT_LT(res.metrics.get("mean_err_pos"), 0.3);
  EXPECT_GT(res.metrics.get("forward_progress"), 0.8 * 0.15 * s.duration);  // it moves along the sine
  // The servos never exceed the 6 N m cap, and they do not apply what eq. 7 asks (paper Fig. 14).
  EXPECT_LE(max_cmd, 6. + 1e-12);
  EXPECT_LE(max_applied, 6. + 1e-6);
  EXPECT_GT(sum_diff / rows, 1e-3);
}

}  // namespace
}  // namespace snakesim
