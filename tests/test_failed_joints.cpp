// Failed joints (paper Sec. IV): through Simulation, a failed joint gets exactly zero torque in both plants,
// from t = 0 or from a given time, with recovery, and with the app's overrides; it shows in the trace's
// failed_j columns and in the metrics' failed_joints.
#include <gtest/gtest.h>

#include <sstream>

#include "batch/run.h"
#include "io/metrics_json.h"
#include "io/trace_csv.h"
#include "sim/simulation.h"

namespace snakesim {
namespace {

struct PlantCase {
  PlantType type;
  Actuation actuation;
};

Scenario FailureScenario(PlantCase plant) {
  Scenario s;
  s.plant.type = plant.type;
  s.plant.actuation = plant.actuation;
  s.controller = ControllerKind::kCostDescent;
  s.reference.kind = ReferenceKind::kRightTurn;
  s.initial.theta_1 = M_PI + M_PI / 6.;
  s.initial.shape = InitialShape::kSerpenoid;
  s.control_period = 0.002;  // two plant steps per control step: the mean applied torque is checked too
  s.duration = 0.3;
  s.failures = {FailureSpec{4, 0., std::numeric_limits<double>::infinity()},  // joint 5 from t = 0
                FailureSpec{1, 0.05, 0.1}};                                   // joint 2 over [0.05, 0.1)
  return s;
}

class FailedJoints : public ::testing::TestWithParam<PlantCase> {};

TEST_P(FailedJoints, GetExactlyZeroTorqueInThePlant) {
  Simulation sim(FailureScenario(GetParam()));
  int rows_with_2_failed = 0, rows_with_8_failed = 0;
  while (sim.time() < 0.3 - 1e-9) {
    const long k = sim.steps();
    if (k == 100) sim.set_joint_failed(7, true);   // the app fails joint 8 at t = 0.2 s ...
    if (k == 125) sim.set_joint_failed(7, false);  // ... and repairs it at t = 0.25 s
    ASSERT_TRUE(sim.step()) << sim.divergence_message();
    const TraceRow& r = sim.last_row();
    const bool f2 = r.t >= 0.05 - 1e-12 && r.t < 0.1 - 1e-12, f8 = k >= 100 && k < 125;
    EXPECT_TRUE(r.failed[4]);
    EXPECT_EQ(r.failed[1], f2) << "t = " << r.t;
    EXPECT_EQ(r.failed[7], f8) << "t = " << r.t;
    rows_with_2_failed += f2;
    rows_with_8_failed += f8;
    const Eigen::VectorXd plant_tau = sim.plant().applied_torque();
    for (int j = 0; j < 9; ++j) {
      if (r.failed[j]) {
        EXPECT_EQ(r.tau_cmd(j), 0.) << "joint " << j + 1 << " at t = " << r.t;
        EXPECT_EQ(r.tau(j), 0.) << "joint " << j + 1 << " at t = " << r.t;
        EXPECT_EQ(plant_tau(j), 0.) << "joint " << j + 1 << " at t = " << r.t;
      }
    }
    // The working joints do get torque.
    EXPECT_GT(r.tau.norm(), 0.);
  }
  EXPECT_EQ(rows_with_2_failed, 25);
  EXPECT_EQ(rows_with_8_failed, 25);
}

TEST_P(FailedJoints, ShowInMetricsAndTrace) {
  Scenario s = FailureScenario(GetParam());
  RunOptions opt;
  bool overridden = false;
  opt.on_step = [&overridden](const Simulation& sim) {
    // Checking the trace row format against a failure in progress.
    if (sim.steps() == 30) {
      const std::string line = TraceLine(sim.last_row());
      const std::vector<std::string> cols = TraceColumns(10);
      std::vector<std::string> vals;
      std::stringstream ss(line.substr(0, line.size() - 1));
      for (std::string v; std::getline(ss, v, ',');) vals.push_back(v);
      EXPECT_EQ(vals.size(), cols.size());
      for (size_t i = 0; i < cols.size(); ++i) {
        if (cols[i] == "failed_5" || cols[i] == "failed_2") {
          EXPECT_EQ(vals[i], "1") << cols[i];
        }
        if (cols[i] == "failed_3" || cols[i] == "tau_5") {
          EXPECT_EQ(vals[i], "0") << cols[i];
        }
      }
      overridden = true;
    }
    return true;
  };
  const RunResult r = RunScenario(s, opt);
  EXPECT_TRUE(overridden);
  EXPECT_EQ(r.metrics.failed_joints, (std::vector<int>{2, 5}));
  const std::string json = MetricsJson(r.metrics, s);
  EXPECT_NE(json.find("\"failed_joints\": [\n    2,\n    5\n  ]"), std::string::npos) << json;
}

// Box2D with torque actuation, the model, and Box2D's velocity servos (paper Sec. VI: max torque |τ_i| = 0).
INSTANTIATE_TEST_SUITE_P(BothPlants, FailedJoints,
                         ::testing::Values(PlantCase{PlantType::kBox2d, Actuation::kTorque},
                                           PlantCase{PlantType::kModel, Actuation::kTorque},
                                           PlantCase{PlantType::kBox2d, Actuation::kServo}),
                         [](const auto& info) {
                           return std::string(ToString(info.param.type)) + "_" +
                                  ToString(info.param.actuation);
                         });

}  // namespace
}  // namespace snakesim
