// `--shard I/N` and `snakesim merge`: the shards of sweep, table and atlas merged equal the unsharded
// output, file by file (wall times masked), and merge refuses incomplete or mixed shard sets.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "tests/cli/atlas_support.h"
#include "tests/cli/cli_runner.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Cli;
using test::MakeCli;
using test::MaskCsvColumn;
using test::Slurp;

// Runs `cmd --out DIR/whole` and `cmd --shard i/n --out DIR/sI` for every i, merges the shards into
// DIR/merged and returns the merge's exit status.
int ShardRunAll(const Cli& cli, const std::string& cmd, int n) {
  if (int rc = cli(cmd + " --out " + cli.dir + "/whole"); rc != 0) return 100 + rc;
  std::string shards;
  for (int i = 1; i <= n; ++i) {
    const std::string dir = cli.dir + "/s" + std::to_string(i);
    if (int rc = cli(cmd + " --shard " + std::to_string(i) + "/" + std::to_string(n) + " --out " + dir);
        rc != 0)
      return 200 + rc;
    shards += " " + dir;
  }
  return cli("merge" + shards + " --out " + cli.dir + "/merged");
}

void ShardExpectSame(const Cli& cli, const std::string& file, bool csv) {
  const std::string a = Slurp(cli.dir + "/whole/" + file), b = Slurp(cli.dir + "/merged/" + file);
  ASSERT_FALSE(a.empty()) << file;
  if (csv)
    EXPECT_EQ(MaskCsvColumn(a, "wall_seconds"), MaskCsvColumn(b, "wall_seconds")) << file;
  else
    EXPECT_EQ(a, b) << file;
}

TEST(CliShard, SweepShardsMergeToTheUnshardedSweep) {
  const Cli cli = MakeCli("cli_shard_sweep");
  if (cli.exe.empty()) return;
  ASSERT_EQ(ShardRunAll(cli,
                        "sweep case1_sine_truth --param reference.vx --from 0.02 --to 0.08 --step 0.01 "
                        "--duration 1 --traces --trace-every 100",
                        3),
            0)
      << cli.log();
  ShardExpectSame(cli, "sweep.csv", true);
  EXPECT_EQ(test::CsvRows(Slurp(cli.dir + "/merged/sweep.csv")).size(), 8u);
  for (const char* run : {"000", "003", "006"})
    EXPECT_EQ(Slurp(cli.dir + "/whole/runs/" + std::string(run) + "/trace.csv"),
              Slurp(cli.dir + "/merged/runs/" + std::string(run) + "/trace.csv"))
        << run;
  EXPECT_FALSE(std::filesystem::exists(cli.dir + "/merged/shard.json"));
  // Shard 2/3 ran runs 1 and 4 only.
  EXPECT_EQ(test::CsvRows(Slurp(cli.dir + "/s2/sweep.csv")).size(), 3u);
  EXPECT_NE(Slurp(cli.dir + "/s2/shard.json").find("\"runs\": [\n    1,\n    4\n  ]"), std::string::npos)
      << Slurp(cli.dir + "/s2/shard.json");
}

TEST(CliShard, TableShardsMergeToTheUnshardedTable) {
  const Cli cli = MakeCli("cli_shard_table");
  if (cli.exe.empty()) return;
  ASSERT_EQ(ShardRunAll(cli, "table case1_sine_truth case2_sine_truth --set duration=1", 2), 0) << cli.log();
  ShardExpectSame(cli, "table.md", false);
  ShardExpectSame(cli, "table.csv", true);
  EXPECT_EQ(test::CsvRows(Slurp(cli.dir + "/merged/table.csv")).size(), 5u);  // 2 scenarios x 2 plants
}

TEST(CliShard, AtlasShardsMergeToTheUnshardedAtlas) {
  const Cli cli = MakeCli("cli_shard_atlas");
  if (cli.exe.empty()) return;
  ASSERT_EQ(
      ShardRunAll(cli, "atlas case1_right_turn_truth --joints 2,5,8 --times 0,1 --seeds 1,2 --duration 2", 4),
      0)
      << cli.log();
  ShardExpectSame(cli, "atlas.csv", true);
  ShardExpectSame(cli, "atlas.md", false);
  for (const char* f : {"fig/mean_err_pos_cost_descent.png", "fig/tracked_cost_descent.png"})
    ShardExpectSame(cli, f, false);
  EXPECT_EQ(test::CsvRows(Slurp(cli.dir + "/merged/atlas.csv")).size(), 15u);  // 2 seeds x (1 + 3 x 2)
  // A shard writes no report of its own.
  EXPECT_FALSE(std::filesystem::exists(cli.dir + "/s1/atlas.md"));
}

// report.md with its wall times ("12.3 s wall") and the output directory of its command line masked.
std::string ShardMaskReport(std::string md, const std::string& out) {
  md = std::regex_replace(md, std::regex("[0-9.]+ s wall"), "* s wall");
  for (size_t p = 0; (p = md.find(out, p)) != std::string::npos;) md.replace(p, out.size(), "OUT");
  return md;
}

TEST(CliShard, ReproduceShardsMergeToTheUnshardedReport) {
  const Cli cli = MakeCli("cli_shard_reproduce");
  if (cli.exe.empty()) return;
  ASSERT_EQ(ShardRunAll(cli, "reproduce --quick --jobs 2", 2), 0) << cli.log();
  ShardExpectSame(cli, "table.csv", true);
  ShardExpectSame(cli, "sweep.csv", true);
  ShardExpectSame(cli, "summary.md", false);
  EXPECT_EQ(ShardMaskReport(Slurp(cli.dir + "/whole/report.md"), cli.dir + "/whole"),
            ShardMaskReport(Slurp(cli.dir + "/merged/report.md"), cli.dir + "/merged"));
  int figures = 0;
  for (const auto& e : std::filesystem::directory_iterator(cli.dir + "/whole/fig")) {
    ShardExpectSame(cli, "fig/" + e.path().filename().string(), false);
    ++figures;
  }
  EXPECT_GE(figures, 10);
  ShardExpectSame(cli, "runs/case1_sine.box2d/trace.csv", false);
  EXPECT_FALSE(std::filesystem::exists(cli.dir + "/s1/report.md"));  // a shard writes no report
  EXPECT_FALSE(std::filesystem::exists(cli.dir + "/merged/reproduce_runs.csv"));
}

TEST(CliShard, MergeRefusesMissingDuplicateAndMixedShards) {
  const Cli cli = MakeCli("cli_shard_bad");
  if (cli.exe.empty()) return;
  const std::string d = cli.dir;
  const std::string atlas = "atlas case1_right_turn_truth --joints 2,3 --duration 0.5";
  ASSERT_EQ(cli(atlas + " --shard 1/2 --out " + d + "/a1"), 0) << cli.log();
  ASSERT_EQ(cli(atlas + " --shard 2/2 --out " + d + "/a2"), 0) << cli.log();
  ASSERT_EQ(cli("atlas case1_right_turn_truth --joints 2,4 --duration 0.5 --shard 2/2 --out " + d + "/b2"), 0)
      << cli.log();
  EXPECT_EQ(cli("merge " + d + "/a1 --out " + d + "/m"), 2);
  EXPECT_NE(cli.log().find("missing shard(s) 2/2"), std::string::npos) << cli.log();
  EXPECT_EQ(cli("merge " + d + "/a1 " + d + "/a1 --out " + d + "/m"), 2);
  EXPECT_NE(cli.log().find("given twice"), std::string::npos) << cli.log();
  EXPECT_EQ(cli("merge " + d + "/a1 " + d + "/b2 --out " + d + "/m"), 2);
  EXPECT_NE(cli.log().find("another run list"), std::string::npos) << cli.log();
  EXPECT_EQ(cli("merge " + d + "/nowhere --out " + d + "/m"), 2);
  EXPECT_NE(cli.log().find("not a shard directory"), std::string::npos) << cli.log();
  EXPECT_EQ(cli("merge " + d + "/a1 " + d + "/a2 --out " + d + "/m"), 0) << cli.log();
  EXPECT_EQ(test::CsvRows(Slurp(d + "/m/atlas.csv")).size(), 4u);
}

}  // namespace
}  // namespace snakesim
