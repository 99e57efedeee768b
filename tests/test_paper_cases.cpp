// Closed-loop runs of the paper's scenarios with the true state (the _truth variants), on both plants (100 s
// each; the EKF runs with noise are in tests/test_estimation.cpp):
//   Case 1 and Case 2 right turn track within 2× the paper's errors (the figures are in each scenario file's
//   "paper" object) with bounded torque; a constant operator command traces a circle of radius u/ω.
#include <gtest/gtest.h>

#include <Eigen/Dense>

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

// Algebraic (Kåsa) circle fit: minimise Σ (x² + y² + D x + E y + F)².
void FitCircle(const std::vector<Eigen::Vector2d>& p, Eigen::Vector2d& centre, double& radius) {
  Eigen::MatrixXd A(p.size(), 3);
  Eigen::VectorXd b(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    A.row(i) << p[i].x(), p[i].y(), 1.;
    b(i) = -p[i].squaredNorm();
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  centre = -0.5 * c.head<2>();
  radius = std::sqrt(centre.squaredNorm() - c(2));
}

TEST(OperatorReference, ConstantTurnRateTracesACircleOfTheCommandedRadius) {
  Scenario s = LoadScenario(std::string(SNAKESIM_SOURCE_DIR) + "/assets/scenarios/default.json");
  ASSERT_EQ(s.reference.kind, ReferenceKind::kOperator);
  const double u = 0.1, omega = 0.1;  // R = u/ω = 1 m, one turn in 63 s
  s.reference.speed = u;
  s.reference.turn_rate = omega;
  s.duration = 80.;
  std::vector<Eigen::Vector2d> head;
  RunOptions opt;
  opt.on_step = [&head](const Simulation& sim) {
    const TraceRow& r = sim.last_row();
    if (r.t >= 15. && sim.steps() % 100 == 0) head.push_back(r.x.q.head<2>());
    return true;
  };
  const RunResult r = RunScenario(s, opt);
  ASSERT_FALSE(r.metrics.diverged) << r.metrics.divergence;
  Eigen::Vector2d centre;
  double radius = 0.;
  FitCircle(head, centre, radius);
  const double R = u / omega;
  std::cout << "  head circle: radius " << radius << " m (commanded " << R << " m), centre "
            << centre.transpose() << "\n";
  EXPECT_NEAR(radius, R, 0.2 * R);
  // Turning left from the origin with heading θ_1(0) = 0: the commanded centre is (0, R).
  EXPECT_LT((centre - Eigen::Vector2d(0., R)).norm(), 0.2 * R);
}

}  // namespace
}  // namespace snakesim
