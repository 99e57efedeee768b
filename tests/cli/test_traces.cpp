// `--trace-format csv|h5`, `--trace-every K` and `--trace none` on `run` and `sweep` (the executable).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/trace_csv.h"
#include "tests/cli/cli_runner.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Slurp;
using test::SnakesimExe;
using test::TempDir;

using test::Cli;
using test::MakeCli;

TEST(CliTraces, RunWritesH5EveryKthStepOrNone) {
  const Cli cli = MakeCli("cli_traces");
  if (cli.exe.empty()) return;
  const std::string d = cli.dir;
  ASSERT_EQ(cli("run case1_sine_truth --duration 0.3 --out " + d + "/csv"), 0) << cli.log();
  ASSERT_EQ(cli("run case1_sine_truth --duration 0.3 --trace-format h5 --out " + d + "/h5"), 0) << cli.log();
  EXPECT_NE(cli.log().find(d + "/h5/trace.h5"), std::string::npos) << cli.log();
  EXPECT_FALSE(std::filesystem::exists(d + "/h5/trace.csv"));
  const TraceData a = LoadTrace(d + "/csv/trace.csv"), b = LoadTrace(d + "/h5/trace.h5");
  ASSERT_EQ(a.columns, b.columns);
  ASSERT_EQ(a.rows, 300u);
  ASSERT_EQ(b.rows, 300u);
  for (const char* c : {"t", "x_h", "phi_3", "tau_cmd_9"}) EXPECT_EQ(*a.column(c), *b.column(c)) << c;

  ASSERT_EQ(cli("run case1_sine_truth --duration 0.3 --trace h5 --trace-every 10 --out " + d + "/e10"), 0)
      << cli.log();
  const TraceData e = LoadTrace(d + "/e10/trace.h5");
  ASSERT_EQ(e.rows, 30u);
  EXPECT_EQ((*e.column("x_h"))[3], (*a.column("x_h"))[30]);

  // --trace none: metrics only, and an older trace in the directory goes (it is not this run's).
  ASSERT_EQ(cli("run case1_sine_truth --duration 0.3 --trace none --out " + d + "/csv"), 0) << cli.log();
  EXPECT_TRUE(std::filesystem::exists(d + "/csv/metrics.json"));
  EXPECT_FALSE(std::filesystem::exists(d + "/csv/trace.csv"));
  EXPECT_NE(cli.log().find("no trace"), std::string::npos) << cli.log();

  EXPECT_EQ(cli("run case1_sine_truth --trace-format parquet --out " + d + "/x"), 2);
  EXPECT_EQ(cli("run case1_sine_truth --trace-every 0 --out " + d + "/x"), 2);
  EXPECT_EQ(cli("run case1_sine_truth --trace h5 --trace-format csv --out " + d + "/x"), 2);
  EXPECT_NE(cli.log().find("disagree"), std::string::npos) << cli.log();
}

TEST(CliTraces, SweepWritesH5Traces) {
  const Cli cli = MakeCli("cli_sweep_traces");
  if (cli.exe.empty()) return;
  const std::string d = cli.dir;
  ASSERT_EQ(
      cli("sweep case1_sine_truth --param reference.vx --from 0.05 --to 0.06 --step 0.01 --duration 0.2 "
          "--jobs 2 --traces --trace-format h5 --trace-every 4 --out " +
          d + "/s"),
      0)
      << cli.log();
  for (const char* run : {"000", "001"}) {
    const TraceData t = LoadTrace(d + "/s/runs/" + run + "/trace.h5");
    EXPECT_EQ(t.rows, 50u) << run;
    EXPECT_TRUE(std::filesystem::exists(d + "/s/runs/" + run + "/metrics.json"));
  }
  EXPECT_TRUE(std::filesystem::exists(d + "/s/sweep.csv"));
}

}  // namespace
}  // namespace snakesim
