// Headless runs through the shared run loop: determinism, the gait moving head-first, atomic outputs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "batch/run.h"
#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Slurp;
using test::TempDir;

Scenario Gait(double duration) {
  Scenario s = LoadScenario(ResolveScenarioPath("gait"));
  s.duration = duration;
  return s;
}

TEST(Run, SameScenarioTwiceGivesByteIdenticalTrace) {
  for (PlantType plant : {PlantType::kBox2d, PlantType::kModel}) {
    Scenario s = Gait(2.0);
    s.plant.type = plant;
    RunOptions a, b;
    a.out_dir = TempDir("det_a");
    b.out_dir = TempDir("det_b");
    const RunResult ra = RunScenario(s, a), rb = RunScenario(s, b);
    const std::string ta = Slurp(ra.trace_path), tb = Slurp(rb.trace_path);
    ASSERT_GT(ta.size(), 1000u);
    EXPECT_EQ(ta, tb) << ToString(plant);
  }
}

TEST(Run, TraceHasTheDocumentedColumnsAndOneRowPerControlStep) {
  Scenario s = Gait(0.05);
  RunOptions o;
  o.out_dir = TempDir("cols");
  const RunResult r = RunScenario(s, o);
  std::ifstream in(r.trace_path);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,x_h,y_h,theta_1,phi_1,", 0), 0u) << header;
  EXPECT_NE(header.find(",phi_9,dx_h,dy_h,dtheta_1,dphi_1,"), std::string::npos);
  EXPECT_NE(header.find(",dphi_9,tau_1,"), std::string::npos);
  EXPECT_EQ(std::string::npos, header.find("phi_10"));
  int rows = 0;
  double last_t = -1.;
  while (std::getline(in, line)) {
    ++rows;
    last_t = std::stod(line.substr(0, line.find(',')));
  }
  EXPECT_EQ(rows, 50);
  EXPECT_NEAR(last_t, 0.049, 1e-12);
  // Full precision: values read back to the same double.
  EXPECT_NE(Slurp(r.trace_path).find("0.001,"), std::string::npos);
}

TEST(Run, GaitMovesHeadFirst) {
  for (PlantType plant : {PlantType::kBox2d, PlantType::kModel}) {
    Scenario s = Gait(20.0);
    s.plant.type = plant;
    const RunResult r = RunScenario(s);
    const double progress = r.metrics.get("forward_progress");
    std::cout << ToString(plant) << ": head moved " << progress << " m along its initial heading in 20 s\n";
    EXPECT_GT(progress, 0.5) << ToString(plant);
    EXPECT_FALSE(r.metrics.diverged);
  }
}

TEST(Run, OutputsAreCompleteFilesWithNoTemporariesLeft) {
  Scenario s = Gait(0.2);
  RunOptions o;
  o.out_dir = TempDir("atomic");
  RunScenario(s, o);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(o.out_dir)) {
    ++files;
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 2);
  const std::string m = Slurp(o.out_dir + "/metrics.json");
  EXPECT_EQ(m.back(), '\n');
  EXPECT_NE(m.find("\"diverged\": false"), std::string::npos);
}

}  // namespace
}  // namespace snakesim
