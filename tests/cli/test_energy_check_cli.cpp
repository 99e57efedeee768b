// `snakesim run` of a run the energy check stops (Simulation::check_energy, tests/test_energy_check.cpp):
// the paper's right turn at n = 50 on one Box2D world step a plant step exits 3 and prints the reason.
#include <gtest/gtest.h>

#include <string>

#include "tests/cli/cli_runner.h"

namespace snakesim {
namespace {

TEST(CliEnergyCheck, RunPrintsTheEnergyGrowthReasonAndExitsThree) {
  const test::Cli cli = test::MakeCli("cli_energy_check");
  if (cli.exe.empty()) return;
  // The default K_φ = diag(10, 20, …, 20) for the 49 joints, and one world step (the solver rule takes 4).
  std::string k_phi = "[10";
  for (int i = 1; i < 49; ++i) k_phi += ",20";
  k_phi += "]";
  EXPECT_EQ(cli("run case1_right_turn_truth --set robot.n=50 --set 'controller.gains.K_phi=" + k_phi +
                "' --set plant.box2d.substeps=1 --duration 20 --trace none --out " + cli.dir + "/out"),
            3)
      << cli.log();
  const std::string log = cli.log();
  EXPECT_NE(log.find("DIVERGED: energy growth no torque explains"), std::string::npos) << log;
}

}  // namespace
}  // namespace snakesim
