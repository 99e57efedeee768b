// `snakesim atlas`: a small atlas checked row by row against single `snakesim run`s of the same failures,
// its files and figures, and bad input (exit 2 with the offending value).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/metrics.h"
#include "tests/cli/atlas_support.h"
#include "tests/cli/cli_runner.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Cli;
using test::CsvRows;
using test::MakeCli;
using test::Slurp;

TEST(CliAtlas, RowsEqualSingleRunsOfTheSameFailures) {
  const Cli cli = MakeCli("cli_atlas_rows");
  if (cli.exe.empty()) return;
  const std::string d = cli.dir;
  // case2_right_turn_truth has joint 5 failed from t = 0 in its file: the atlas replaces the failures.
  ASSERT_EQ(cli("atlas paper/case2_right_turn_truth --joints 3,7 --times 0,5 --duration 10 --jobs 2 --out " +
                d + "/atlas"),
            0)
      << cli.log();
  const auto rows = CsvRows(Slurp(d + "/atlas/atlas.csv"));
  ASSERT_EQ(rows.size(), 6u);  // header, the baseline, 2 joints x 2 times
  const std::vector<std::string>& head = rows[0];
  auto col = [&](const std::string& name) {
    for (size_t i = 0; i < head.size(); ++i)
      if (head[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  };
  for (const char* c : {"joints", "times", "mode", "seed", "controller", "tracked", "recovered",
                        "recovery_ratio", "healthy_windows", "diverged", "wall_seconds"})
    col(c);
  for (const std::string& m : MetricNames()) col(m);
  const std::vector<std::pair<std::string, std::string>> expect = {
      {"", ""}, {"3", "0"}, {"3", "5"}, {"7", "0"}, {"7", "5"}};
  for (size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    ASSERT_EQ(row.size(), head.size());
    EXPECT_EQ(row[col("joints")], expect[r - 1].first);
    EXPECT_EQ(row[col("times")], expect[r - 1].second);
    EXPECT_EQ(row[col("seed")], "1");
    EXPECT_EQ(row[col("controller")], "cost_descent");
    const std::string failures = row[col("joints")].empty() ? "[]"
                                                            : "[{\"joint\":" + row[col("joints")] +
                                                                  ",\"at\":" + row[col("times")] + "}]";
    const std::string out = d + "/run" + std::to_string(r);
    ASSERT_EQ(cli("run paper/case2_right_turn_truth --duration 10 --trace none --set 'failures=" + failures +
                  "' --out " + out),
              0)
        << cli.log();
    const nlohmann::json m = nlohmann::json::parse(Slurp(out + "/metrics.json"));
    for (const std::string& k : MetricNames()) {
      const std::string cell = row[col(k)];
      if (m[k].is_null()) {
        EXPECT_TRUE(cell == "nan" || cell == "inf" || cell == "-inf") << k << " " << cell;
        continue;
      }
      EXPECT_EQ(std::stod(cell), m[k].get<double>()) << "row " << r << " " << k;
    }
    const bool tracked = !m["diverged"].get<bool>() && m["mean_err_pos"].get<double>() <= 0.15;
    EXPECT_EQ(row[col("tracked")], tracked ? "1" : "0") << r;
    if (!row[col("joints")].empty()) {
      EXPECT_EQ(m["failed_joints"], nlohmann::json::array({std::stoi(row[col("joints")])})) << r;
    }
  }
  // The report and its heatmaps.
  const std::string md = Slurp(d + "/atlas/atlas.md");
  for (const char* s : {"# Failure atlas: case2_right_turn_truth", "## Baseline (no failure)",
                        "fig/mean_err_pos_cost_descent.png", "fig/tracked_cost_descent.png",
                        "Most critical (free): joint", "## Recovered cells"})
    EXPECT_NE(md.find(s), std::string::npos) << s << "\n" << md;
  for (const char* f : {"fig/mean_err_pos_cost_descent.png", "fig/tracked_cost_descent.png"})
    EXPECT_GT(std::filesystem::file_size(d + "/atlas/" + f), 5000u) << f;
}

TEST(CliAtlas, PairsAddAJointByJointHeatmap) {
  const Cli cli = MakeCli("cli_atlas_pairs");
  if (cli.exe.empty()) return;
  const std::string d = cli.dir;
  ASSERT_EQ(
      cli("atlas case1_right_turn_truth --joints 2,4,6 --times 1 --pairs --seeds 1,2 --duration 2 --out " +
          d),
      0)
      << cli.log();
  const auto rows = CsvRows(Slurp(d + "/atlas.csv"));
  ASSERT_EQ(rows.size(), 1u + 2u * (1u + 3u + 3u));  // per seed: baseline, 3 singles, 3 pairs
  EXPECT_EQ(rows[5][0], "2;4");
  EXPECT_EQ(rows[5][1], "1;1");
  EXPECT_EQ(rows[5][2], "free");
  EXPECT_EQ(rows[8][3], "2");  // the second seed's baseline
  const std::string md = Slurp(d + "/atlas.md");
  EXPECT_NE(md.find("fig/pairs_cost_descent_t1.png"), std::string::npos) << md;
  EXPECT_TRUE(std::filesystem::exists(d + "/fig/pairs_cost_descent_t1.png"));
}

// Issue 22's done-when shape (`--joints 3,7 --times 0,50 --seeds 1 --modes free,locked,weak`: 13 rows),
// short: a mode column, the rows mode-major, a locked row equal to `run` with that failure entry, and a
// heatmap section and a ranking per mode.
TEST(CliAtlas, ModesAddAModeColumnAndASectionPerMode) {
  const Cli cli = MakeCli("cli_atlas_modes");
  if (cli.exe.empty()) return;
  const std::string d = cli.dir;
  ASSERT_EQ(
      cli("atlas paper/case2_right_turn_truth --joints 3,7 --times 0,2 --seeds 1 --modes free,locked,weak "
          "--duration 4 --jobs 2 --out " +
          d + "/atlas"),
      0)
      << cli.log();
  const auto rows = CsvRows(Slurp(d + "/atlas/atlas.csv"));
  ASSERT_EQ(rows.size(), 1u + 13u);  // header, 1 + 2 joints x 2 times x 3 modes
  int mode = -1, mean = -1;
  for (size_t i = 0; i < rows[0].size(); ++i) {
    if (rows[0][i] == "mode") mode = static_cast<int>(i);
    if (rows[0][i] == "mean_err_pos") mean = static_cast<int>(i);
  }
  ASSERT_GE(mode, 0);
  ASSERT_GE(mean, 0);
  for (const std::string& h : rows[0]) EXPECT_NE(h, "detector");  // only with --detectors
  const std::vector<std::string> modes = {"free",   "free",   "free", "free", "free", "locked", "locked",
                                          "locked", "locked", "weak", "weak", "weak", "weak"};
  for (size_t r = 1; r < rows.size(); ++r) EXPECT_EQ(rows[r][mode], modes[r - 1]) << r;
  EXPECT_EQ(rows[6][0], "3");  // joint 3 locked at 0 s
  EXPECT_EQ(rows[6][1], "0");
  EXPECT_NE(rows[6][mean], rows[2][mean]);  // the same joint and time free
  ASSERT_EQ(cli("run paper/case2_right_turn_truth --duration 4 --trace none --set "
                "'failures=[{\"joint\":3,\"at\":0,\"mode\":\"locked\"}]' --out " +
                d + "/run"),
            0)
      << cli.log();
  const nlohmann::json m = nlohmann::json::parse(Slurp(d + "/run/metrics.json"));
  EXPECT_EQ(std::stod(rows[6][mean]), m["mean_err_pos"].get<double>());
  const std::string md = Slurp(d + "/atlas/atlas.md");
  for (const char* s : {"### Single failures, mode `free`", "### Single failures, mode `locked`",
                        "### Single failures, mode `weak`", "Most critical (locked): joint",
                        "Most critical (weak): joint", "fig/mean_err_pos_cost_descent_locked.png"})
    EXPECT_NE(md.find(s), std::string::npos) << s << "\n" << md;
  EXPECT_EQ(cli("atlas paper/case2_right_turn_truth --joints 3 --modes free,lockd --duration 1 --out " + d +
                "/bad"),
            2);
  EXPECT_NE(cli.log().find("--modes: 'lockd' is not a failure mode"), std::string::npos) << cli.log();
  EXPECT_NE(cli.log().find("did you mean 'locked'"), std::string::npos) << cli.log();
}

// Issue 23's done-when (`case3_right_turn --joints 2,5 --times 25 --seeds 1,2 --detectors oracle,residual`:
// 12 rows), over 28 s instead of 100: a detector column, the rows detector-major with a baseline per seed
// and detector, detect_delay 0 for the oracle's failures and measured for the residual's, a residual row
// equal to `run` with that detector, and a section and a detection table per detector.
TEST(CliAtlas, DetectorsAddADetectorColumnAndASectionPerDetector) {
  const Cli cli = MakeCli("cli_atlas_detectors");
  if (cli.exe.empty()) return;
  const std::string d = cli.dir;
  ASSERT_EQ(cli("atlas case3_right_turn --joints 2,5 --times 25 --seeds 1,2 --detectors oracle,residual "
                "--duration 28 --jobs 2 --out " +
                d + "/atlas"),
            0)
      << cli.log();
  const auto rows = CsvRows(Slurp(d + "/atlas/atlas.csv"));
  ASSERT_EQ(rows.size(), 1u + 12u);  // header, 2 detectors x 2 seeds x (baseline + 2 joints)
  auto col = [&](const std::string& name) {
    for (size_t i = 0; i < rows[0].size(); ++i)
      if (rows[0][i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  };
  EXPECT_EQ(col("detector"), col("controller") + 1);
  const std::vector<std::string> joints = {"", "2", "5"};
  for (size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    ASSERT_EQ(row.size(), rows[0].size()) << r;
    const std::string detector = r <= 6 ? "oracle" : "residual";
    EXPECT_EQ(row[col("detector")], detector) << r;
    EXPECT_EQ(row[col("seed")], ((r - 1) % 6) < 3 ? "1" : "2") << r;
    EXPECT_EQ(row[col("joints")], joints[(r - 1) % 3]) << r;
    const std::string delay = row[col("detect_delay")];
    if (row[col("joints")].empty()) {
      EXPECT_EQ(delay, "nan") << r;  // nothing failed, nothing to detect
      EXPECT_EQ(row[col("false_alarms")], "0") << r;
    } else if (detector == "oracle") {
      EXPECT_EQ(delay, "0") << r;
      EXPECT_EQ(row[col("detected_joint")], row[col("joints")]) << r;
    } else {
      EXPECT_GT(std::stod(delay), 0.) << r;
      EXPECT_LE(std::stod(delay), 3.) << r;  // issue 23's worst delay
      EXPECT_EQ(row[col("detected_joint")], row[col("joints")]) << r;
      EXPECT_EQ(row[col("detected_mode")], "1") << r;  // free
    }
  }
  // Row 11: seed 2, joint 2, residual; the same run by hand.
  ASSERT_EQ(
      cli("run case3_right_turn --duration 28 --trace none --set seed=2 --set diagnosis.detector=residual "
          "--set 'failures=[{\"joint\":2,\"at\":25}]' --out " +
          d + "/run"),
      0)
      << cli.log();
  const nlohmann::json m = nlohmann::json::parse(Slurp(d + "/run/metrics.json"));
  for (const char* k : {"mean_err_pos", "detect_delay", "mean_err_pos_after_failure"})
    EXPECT_EQ(std::stod(rows[11][col(k)]), m[k].get<double>()) << k;
  const std::string md = Slurp(d + "/atlas/atlas.md");
  for (const char* s : {"## Controller `cost_descent`, detector `oracle`",
                        "## Controller `cost_descent`, detector `residual`",
                        "#### Detection (detector `residual`, mode `free`)", "| all | 4 | 4 | 0 | 0 |",
                        "runs with a false alarm", "fig/mean_err_pos_cost_descent_residual.png"})
    EXPECT_NE(md.find(s), std::string::npos) << s << "\n" << md;
  EXPECT_TRUE(std::filesystem::exists(d + "/atlas/fig/tracked_cost_descent_oracle.png"));
  EXPECT_EQ(
      cli("atlas case3_right_turn --joints 2 --detectors oracle,residul --duration 1 --out " + d + "/bad"),
      2);
  EXPECT_NE(cli.log().find("--detectors: 'residul' is not a detector"), std::string::npos) << cli.log();
  EXPECT_NE(cli.log().find("did you mean 'residual'"), std::string::npos) << cli.log();
}

TEST(CliAtlas, BadInputExitsTwoNamingTheValue) {
  const Cli cli = MakeCli("cli_atlas_bad");
  if (cli.exe.empty()) return;
  const std::string out = " --duration 1 --out " + cli.dir + "/o";
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"case1_right_turn_truth --joints 12" + out, "joint 12 does not exist"},
      {"case1_right_turn_truth --joints 0" + out, "joint 0 does not exist"},
      {"case1_right_turn_truth --joints 2,x" + out, "--joints 2,x"},
      {"case1_right_turn_truth --times 1" + out, "--times: 1 s is outside the run"},
      {"case1_right_turn_truth --times 0,-2" + out, "--times: -2 s"},
      {"case1_right_turn_truth --joints 3 --pairs" + out, "--pairs needs at least two joints"},
      {"case1_right_turn_truth --controllers nonsense" + out, "nonsense"},
      {"case1_right_turn_truth --shard 3/2" + out, "--shard 3/2"},
      {"case1_right_turn_truth --shard 0/2" + out, "--shard 0/2"},
      {"case1_right_turn_truth --shard 2" + out, "--shard 2"},
      {"no_such_scenario" + out, "no_such_scenario"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(cli("atlas " + c.args), 2) << c.args << "\n" << cli.log();
    EXPECT_NE(cli.log().find("snakesim: error: "), std::string::npos) << cli.log();
    EXPECT_NE(cli.log().find(c.message), std::string::npos) << c.args << "\n" << cli.log();
  }
  EXPECT_FALSE(std::filesystem::exists(cli.dir + "/o/atlas.csv"));
  for (const char* cmd : {"sweep case1_sine_truth --param reference.vx --from 0.05 --to 0.06 --step 0.01",
                          "table case1_sine_truth"}) {
    EXPECT_EQ(cli(std::string(cmd) + " --shard 5/4 --out " + cli.dir + "/s"), 2) << cmd << cli.log();
    EXPECT_NE(cli.log().find("--shard 5/4"), std::string::npos) << cli.log();
  }
}

}  // namespace
}  // namespace snakesim
