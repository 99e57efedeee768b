// `snakesim tune`: the issue's "done when" command (shortened to 30 s runs), its files, the tuned scenario
// running, a SIGINT mid-tuning resumed bit for bit, and one bad-gains message through every front end.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "session/requests.h"
#include "session/session.h"
#include "tests/cli/atlas_support.h"
#include "tests/cli/cli_runner.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Cli;
using test::CsvRows;
using test::MakeCli;
using test::Slurp;

int Lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

TEST(CliTune, TheIssuesCommandWritesItsFilesAndTheTunedScenarioRuns) {
  const Cli cli = MakeCli("cli_tune_done_when");
  if (cli.exe.empty()) return;
  const std::string out = cli.dir + "/tune";
  ASSERT_EQ(cli("tune case2_right_turn --param controller.gains.K_phi --tie --range 1:100 --log --joints 5 "
                "--times 25 --tune-seeds 1 --eval-seeds 2 --budget 8 --duration 30 --jobs 2 --out " +
                out),
            0)
      << cli.log();
  const std::string history = Slurp(out + "/history.csv");
  EXPECT_EQ(Lines(history), 9) << history;  // the header and 8 evaluations
  const auto rows = CsvRows(history);
  EXPECT_EQ(rows[0][0], "eval");
  EXPECT_EQ(rows[0][2], "controller.gains.K_phi");
  const nlohmann::json j = nlohmann::json::parse(Slurp(out + "/tune.json"));
  EXPECT_EQ(j["protocol"]["tune_seeds"], nlohmann::json({1}));
  EXPECT_EQ(j["protocol"]["eval_seeds"], nlohmann::json({2}));
  EXPECT_EQ(j["tunings"][0]["evaluations"], 8);
  const double best = j["best"]["controller.gains.K_phi"].get<double>();
  EXPECT_GE(best, 1.);
  EXPECT_LE(best, 100.);
  EXPECT_EQ(j["evaluation"]["tuned"]["runs"], 2);
  const std::string md = Slurp(out + "/tune.md");
  for (const char* s :
       {"# Tuning: case2_right_turn", "evaluation seeds 2", "fig/convergence.png", "| scenario's |"})
    EXPECT_NE(md.find(s), std::string::npos) << s << "\n" << md;
  EXPECT_GT(std::filesystem::file_size(out + "/fig/convergence.png"), 10000u);
  // The tuned scenario is a scenario file: it runs, with the tuned K_phi in every entry.
  const nlohmann::json tuned = nlohmann::json::parse(Slurp(out + "/tuned.json"));
  EXPECT_EQ(tuned["controller"]["gains"]["K_phi"], nlohmann::json(std::vector<double>(9, best)));
  ASSERT_EQ(cli("run " + out + "/tuned.json --duration 2 --trace none --out " + cli.dir + "/run"), 0)
      << cli.log();
}

// A tuning killed by SIGINT after some evaluations, resumed: the history equals an uninterrupted one's.
TEST(CliTune, ASigintMidTuningResumesWithTheSameHistoryBitForBit) {
  const Cli cli = MakeCli("cli_tune_sigint");
  if (cli.exe.empty()) return;
  const std::string args =
      " paper/case2_right_turn_truth --param controller.gains.K_w2.0 --range 50:2000 --log --param "
      "controller.gains.K_w1.0 --range 0.5:8 --joints 5 --times 2 --set plant.type=model --duration 4 "
      "--budget 7 "
      "--jobs 1";
  ASSERT_EQ(cli("tune" + args + " --out " + cli.dir + "/full"), 0) << cli.log();
  const std::string cut = cli.dir + "/cut";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string cmd =
        "exec " + cli.exe + " tune" + args + " --out " + cut + " > " + cli.dir + "/cut.log 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (Lines(Slurp(cut + "/history.csv")) < 4 &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << Slurp(cli.dir + "/cut.log");
  EXPECT_EQ(WEXITSTATUS(status), 130) << Slurp(cli.dir + "/cut.log");
  const int done = Lines(Slurp(cut + "/history.csv")) - 1;
  EXPECT_GE(done, 3);
  EXPECT_LT(done, 7) << "the tuning finished before the signal: nothing was resumed";
  EXPECT_FALSE(std::filesystem::exists(cut + "/tune.json"));
  ASSERT_EQ(cli("tune" + args + " --resume " + cut), 0) << cli.log();
  EXPECT_EQ(Slurp(cut + "/history.csv"), Slurp(cli.dir + "/full/history.csv"));
  const nlohmann::json j = nlohmann::json::parse(Slurp(cut + "/tune.json"));
  EXPECT_EQ(j["tunings"][0]["resumed"].get<int>(), done);
  EXPECT_EQ(j["best"], nlohmann::json::parse(Slurp(cli.dir + "/full/tune.json"))["best"]);
}

// The evaluation of a finished tuning in two shards (a Slurm array), merged: the same runs and the same
// evaluation as the unsharded tuning's.
TEST(CliTune, TheEvaluationShardsAndMergesIntoTheUnshardedReport) {
  const Cli cli = MakeCli("cli_tune_shard");
  if (cli.exe.empty()) return;
  const std::string d = cli.dir,
                    args =
                        " paper/case2_right_turn_truth --param controller.gains.K_w2.0 --range 50:2000 --log "
                        "--joints 3,5 --times 2 --set plant.type=model --duration 4 --tune-seeds 1 "
                        "--eval-seeds 2,3 --jobs 2";
  ASSERT_EQ(cli("tune" + args + " --budget 3 --out " + d + "/t"), 0) << cli.log();
  for (int i = 1; i <= 2; ++i)
    ASSERT_EQ(cli("tune" + args + " --budget 3 --resume " + d + "/t --shard " + std::to_string(i) +
                  "/2 --out " + d + "/s" + std::to_string(i)),
              0)
        << cli.log();
  ASSERT_EQ(cli("merge " + d + "/s1 " + d + "/s2 --out " + d + "/m"), 0) << cli.log();
  for (const char* f : {"eval_scenario.csv", "eval_tuned.csv"})
    EXPECT_EQ(test::MaskCsvColumn(Slurp(d + "/m/" + f), "wall_seconds"),
              test::MaskCsvColumn(Slurp(d + "/t/" + f), "wall_seconds"))
        << f;
  const nlohmann::json a = nlohmann::json::parse(Slurp(d + "/t/tune.json")),
                       b = nlohmann::json::parse(Slurp(d + "/m/tune.json"));
  EXPECT_EQ(a["evaluation"], b["evaluation"]);
  EXPECT_EQ(a["best"], b["best"]);
  const std::string md = Slurp(d + "/m/tune.md");
  const std::string table = md.substr(md.find("## Evaluation"));
  EXPECT_EQ(table, Slurp(d + "/t/tune.md").substr(Slurp(d + "/t/tune.md").find("## Evaluation")));
  // A tuning that has not finished cannot be sharded.
  EXPECT_EQ(cli("tune" + args + " --budget 5 --resume " + d + "/t --shard 1/2 --out " + d + "/s3"), 2);
  EXPECT_NE(cli.log().find("the tuning is not finished"), std::string::npos) << cli.log();
}

// The same bad gains (K_w1 = [-1, 2, 3]) through the window's request, a script, Python and the command line:
// one validator (CheckGains), one message.
TEST(CliFrontEnds, TheSameBadGainsGetTheSameMessageEverywhere) {
  const Cli cli = MakeCli("cli_bad_gains");
  if (cli.exe.empty()) return;
  const std::string msg = "controller.gains.K_w1[0] = -1: must be a finite number >= 0";
  // The window's request (what the gains panel posts).
  Session s(LoadScenario(ResolveScenarioPath("default")));
  ControllerGains g = s.gains();
  g.K_w1(0) = -1.;
  RequestQueue q;
  q.post(SetGains{g});
  const std::vector<std::string> m = ApplyRequests(s, q);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NE(m[0].find(msg), std::string::npos) << m[0];
  // A script, headless.
  {
    std::ofstream f(cli.dir + "/bad.script");
    f << "0.1 gain K_w1 -1 2 3\n0.5 end\n";
  }
  EXPECT_NE(cli("script " + cli.dir + "/bad.script --headless --size 320x240"), 0);
  EXPECT_NE(cli.log().find(msg), std::string::npos) << cli.log();
  // The command line.
  EXPECT_EQ(cli("run default --duration 0.1 --set 'controller.gains.K_w1=[-1,2,3]' --out " + cli.dir + "/r"),
            2);
  EXPECT_NE(cli.log().find(msg), std::string::npos) << cli.log();
#ifdef SNAKESIM_PYTHON_BUILT
  const std::string py = std::string("PYTHONPATH=") + SNAKESIM_PYTHON_DIR + " " + SNAKESIM_PYTHON_EXE +
                         " -c \"import snakesim; snakesim.Simulation('default').set_gains(K_w1=[-1, 2, 3])\"";
  EXPECT_NE(std::system((py + " > " + cli.dir + "/py.log 2>&1").c_str()), 0);
  EXPECT_NE(Slurp(cli.dir + "/py.log").find(msg), std::string::npos) << Slurp(cli.dir + "/py.log");
#endif
}

}  // namespace
}  // namespace snakesim
