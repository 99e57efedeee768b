// The operator reference (sim/operator_reference.h) in closed loop: a constant operator command on the
// default scenario traces a circle of radius u/ω about the commanded centre.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <iostream>
#include <vector>

#include "batch/run.h"
#include "io/scenario_file.h"

namespace snakesim {
namespace {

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
