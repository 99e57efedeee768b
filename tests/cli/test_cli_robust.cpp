// A CLI that never loses output (issue 16), through the executable: usage errors exit 2 with
// "snakesim: error: " and the option; a bad --out is refused before any simulation; SIGINT/SIGTERM remove the
// unfinished files and exit 130/143; a second run into a busy directory fails at once naming the first;
// scenario paths that are not files say what they are; duplicate JSON keys are errors; `run --set` and
// `run -`; progress only on a terminal.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "io/assets.h"
#include "io/trace_csv.h"
#include "tests/cli/cli_runner.h"
#include "tests/missing_package.h"
#include "tests/test_support.h"

extern char** environ;

namespace snakesim {
namespace {

namespace fs = std::filesystem;
using test::Slurp;
using test::SnakesimExe;
using test::TempDir;

using test::Cli;
using test::MakeCli;

// Starts `exe args…` with stdout and stderr into log; returns its pid.
pid_t Spawn(const std::string& exe, std::vector<std::string> args, const std::string& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  args.insert(args.begin(), exe);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

bool WaitFor(const std::function<bool()>& ok, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (ok()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return ok();
}

std::vector<std::string> Temporaries(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) out.push_back(e.path().string());
  return out;
}

TEST(CliRobust, UsageErrorsExit2WithThePrefixAndTheOption) {
  const Cli cli = MakeCli("cli_usage");
  if (cli.exe.empty()) return;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run case1_sine_truth --plant garbage", "--plant"},
      {"run case1_sine_truth --duration -1", "--duration"},
      {"render --at -5 --out " + cli.dir + "/x.png", "--at"},
      {"plot /nonexistent.csv --out " + cli.dir + "/f.png", "/nonexistent.csv"},
      {"run", "scenario"},
      {"frobnicate", "frobnicate"},
      {"run case1_sine_truth --no-such-flag", "--no-such-flag"},
      {"sweep case1_sine_truth --param reference.vx --from 0 --to 1 --step 1 --trace-every 0",
       "--trace-every"},
  };
  for (const auto& [args, option] : cases) {
    EXPECT_EQ(cli(args), 2) << args << "\n" << cli.log();
    const std::string log = cli.log();
    EXPECT_EQ(log.rfind("snakesim: error: ", 0), 0u) << args << "\n" << log;
    EXPECT_NE(log.find(option), std::string::npos) << args << "\n" << log;
  }
  EXPECT_EQ(cli("run --help"), 0);
  EXPECT_NE(cli.log().find("--trace-format"), std::string::npos);
}

TEST(CliRobust, BadOutIsRefusedBeforeAnySimulation) {
  const Cli cli = MakeCli("cli_out");
  if (cli.exe.empty()) return;
  EXPECT_EQ(cli("run case1_right_turn_truth --duration 0.2 --out ''"), 2) << cli.log();
  EXPECT_NE(cli.log().find("snakesim: error: --out '': empty"), std::string::npos) << cli.log();
  EXPECT_EQ(cli.log().find("wrote"), std::string::npos) << cli.log();
  std::ofstream(cli.dir + "/file") << "x";
  // A 1e6 s run: it would take hours, so exit 2 at once shows that nothing was simulated.
  EXPECT_EQ(cli("run case1_right_turn_truth --duration 1000000 --out " + cli.dir + "/file"), 2) << cli.log();
  EXPECT_NE(cli.log().find("not a directory"), std::string::npos) << cli.log();
  EXPECT_EQ(cli("sweep case1_sine_truth --param reference.vx --from 0.1 --to 0.2 --step 0.1 --out ''"), 2);
  EXPECT_EQ(cli("table paper/case1_sine_truth --out " + cli.dir + "/file/sub"), 2) << cli.log();
  if (::geteuid() != 0) {  // root writes anywhere
    fs::create_directories(cli.dir + "/ro");
    fs::permissions(cli.dir + "/ro", fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_EQ(cli("run case1_right_turn_truth --duration 1000000 --out " + cli.dir + "/ro"), 2);
    EXPECT_NE(cli.log().find("not writable"), std::string::npos) << cli.log();
  }
}

TEST(CliRobust, InterruptRemovesTheUnfinishedFilesAndKeepsTheComplete) {
  const Cli cli = MakeCli("cli_signal");
  if (cli.exe.empty()) return;
  for (const int sig : {SIGINT, SIGTERM}) {
    const std::string out = cli.dir + "/out" + std::to_string(sig);
    // A complete trace and metrics from an earlier run stay.
    ASSERT_EQ(cli("run case1_sine_truth --duration 0.05 --out " + out), 0) << cli.log();
    const std::string before = Slurp(out + "/trace.csv");
    const pid_t pid = Spawn(cli.exe, {"run", "case1_right_turn_truth", "--duration", "100000", "--out", out},
                            cli.dir + "/spawn.log");
    ASSERT_TRUE(WaitFor([&] { return !Temporaries(out).empty(); }, 60.)) << Slurp(cli.dir + "/spawn.log");
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    kill(pid, sig);
    int st = 0;
    ASSERT_EQ(waitpid(pid, &st, 0), pid);
    ASSERT_TRUE(WIFEXITED(st)) << "killed by the signal instead of exiting";
    EXPECT_EQ(WEXITSTATUS(st), sig == SIGINT ? 130 : 143);
    const std::string log = Slurp(cli.dir + "/spawn.log");
    EXPECT_NE(log.find(sig == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)"), std::string::npos)
        << log;
    EXPECT_NE(log.find("trace.csv.tmp." + std::to_string(pid)), std::string::npos) << log;
    EXPECT_NE(log.find("complete are kept"), std::string::npos) << log;
    EXPECT_TRUE(Temporaries(out).empty());
    EXPECT_FALSE(fs::exists(out + "/.snakesim.lock"));
    EXPECT_EQ(Slurp(out + "/trace.csv"), before);
    EXPECT_TRUE(fs::exists(out + "/metrics.json"));
  }
}

TEST(CliRobust, SecondRunIntoABusyDirectoryFailsAtOnceNamingTheFirst) {
  const Cli cli = MakeCli("cli_lock");
  if (cli.exe.empty()) return;
  const std::string out = cli.dir + "/out";
  const pid_t pid = Spawn(cli.exe, {"run", "case1_right_turn_truth", "--duration", "100000", "--out", out},
                          cli.dir + "/spawn.log");
  ASSERT_TRUE(WaitFor([&] { return !Temporaries(out).empty(); }, 60.)) << Slurp(cli.dir + "/spawn.log");
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(cli("run case1_sine_truth --duration 0.1 --out " + out), 2) << cli.log();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.);
  EXPECT_NE(cli.log().find("another snakesim (pid " + std::to_string(pid) + ")"), std::string::npos)
      << cli.log();
  EXPECT_EQ(cli("sweep case1_sine_truth --param reference.vx --from 0.1 --to 0.2 --step 0.1 --out " + out),
            2);
  kill(pid, SIGTERM);
  int st = 0;
  waitpid(pid, &st, 0);
  // Free again: the next run goes in.
  EXPECT_EQ(cli("run case1_sine_truth --duration 0.1 --out " + out), 0) << cli.log();
  EXPECT_FALSE(fs::exists(out + "/.snakesim.lock"));
}

TEST(CliRobust, ScenarioPathsThatAreNotFilesSayWhatTheyAre) {
  const Cli cli = MakeCli("cli_paths");
  if (cli.exe.empty()) return;
  const std::string d = cli.dir;
  fs::create_symlink(d + "/loop", d + "/loop");
  fs::create_directories(d + "/adir");
  ASSERT_EQ(::mkfifo((d + "/fifo").c_str(), 0644), 0);
  fs::create_symlink(d + "/nowhere", d + "/dangling");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {d + "/loop", "is a symbolic link loop"},         {d + "/adir", "is a directory"},
      {d + "/fifo", "is a named pipe (FIFO)"},          {"/dev/zero", "is a device"},
      {d + "/dangling", "is a dangling symbolic link"},
  };
  for (const auto& [path, what] : cases) {
    EXPECT_EQ(cli("run " + path + " --out " + d + "/o"), 2) << path << "\n" << cli.log();
    EXPECT_NE(cli.log().find("snakesim: error: " + path + ": " + what), std::string::npos) << cli.log();
    EXPECT_EQ(cli.log().find("internal error"), std::string::npos) << cli.log();
  }
}

TEST(CliRobust, DuplicateJsonKeysNameTheKeyAndBothLines) {
  const Cli cli = MakeCli("cli_dup");
  if (cli.exe.empty()) return;
  std::ofstream(cli.dir + "/dup.json") << "{\n  \"robot\": {\n    \"n\": 5,\n    // a comment \"n\": 1\n"
                                          "    \"n\": 6\n  },\n  \"duration\": 0.1\n}\n";
  EXPECT_EQ(cli("run " + cli.dir + "/dup.json --out " + cli.dir + "/o"), 2);
  EXPECT_NE(cli.log().find("dup.json: duplicate key 'robot.n' at lines 3 and 5"), std::string::npos)
      << cli.log();
  std::ofstream(cli.dir + "/dup2.json") << R"({"duration": 0.1, "x": [{"a": 1}, {"a": 2, "a": 3}]})";
  EXPECT_EQ(cli("run " + cli.dir + "/dup2.json --out " + cli.dir + "/o"), 2);
  EXPECT_NE(cli.log().find("duplicate key 'x.1.a' at lines 1 and 1"), std::string::npos) << cli.log();
  // The same key in different objects is not a duplicate.
  std::ofstream(cli.dir + "/ok.json")
      << R"({"duration": 0.05, "robot": {"n": 4}, "plant": {"type": "model"}})";
  EXPECT_EQ(cli("run " + cli.dir + "/ok.json --out " + cli.dir + "/o"), 0) << cli.log();
}

TEST(CliRobust, RunSetAndStandardInput) {
  const Cli cli = MakeCli("cli_set");
  if (cli.exe.empty()) return;
  const std::string d = cli.dir;
  std::ofstream(d + "/small.json") << R"({"duration": 0.05, "robot": {"n": 3}})";
  ASSERT_EQ(cli("run " + d + "/small.json --set robot.n=6 --set plant.type=model --out " + d + "/s"), 0)
      << cli.log();
  const TraceData t = LoadTrace(d + "/s/trace.csv");
  EXPECT_EQ(t.columns, TraceColumns(6));
  EXPECT_EQ(t.rows, 50u);
  EXPECT_NE(Slurp(d + "/s/metrics.json").find("\"plant\": \"model\""), std::string::npos)
      << Slurp(d + "/s/metrics.json");
  EXPECT_EQ(cli("run case1_sine_truth --set robot.n=1 --out " + d + "/s"), 2);
  EXPECT_NE(cli.log().find("robot.n"), std::string::npos) << cli.log();
  EXPECT_EQ(cli("run case1_sine_truth --set robot.n --out " + d + "/s"), 2);
  EXPECT_NE(cli.log().find("KEY=VALUE"), std::string::npos) << cli.log();

  // `run -`: the scenario from standard input, equal to the same file given by name.
  const std::string file = ResolveScenarioPath("case1_sine_truth");
  ASSERT_EQ(cli("run - --duration 0.1 --out " + d + "/in < " + file), 0) << cli.log();
  ASSERT_EQ(cli("run " + file + " --duration 0.1 --out " + d + "/file"), 0) << cli.log();
  EXPECT_EQ(Slurp(d + "/in/trace.csv"), Slurp(d + "/file/trace.csv"));
  std::ofstream(d + "/noname.json") << R"({"duration": 0.05, "robot": {"n": 3}})";
  ASSERT_EQ(cli("run - --out " + d + "/in2 < " + d + "/noname.json"), 0) << cli.log();
  EXPECT_NE(Slurp(d + "/in2/metrics.json").find("\"scenario\": \"stdin\""), std::string::npos);
  EXPECT_EQ(cli("run - --out " + d + "/in3 < /dev/null"), 2);
  EXPECT_NE(cli.log().find("<stdin>: no scenario JSON on standard input"), std::string::npos) << cli.log();
  std::ofstream(d + "/bad.json") << R"({"duration": 0.05, "robot": {"n": 1}})";
  EXPECT_EQ(cli("run - --out " + d + "/in3 < " + d + "/bad.json"), 2);
  EXPECT_NE(cli.log().find("<stdin>: robot.n"), std::string::npos) << cli.log();
}

TEST(CliRobust, ProgressOnlyOnATerminal) {
  const Cli cli = MakeCli("cli_progress");
  if (cli.exe.empty()) return;
  const std::string sweep = cli.exe +
                            " sweep case1_sine_truth --param reference.vx --from 0.05 --to 0.08 --step 0.01 "
                            "--duration 0.3 --jobs 1 --out " +
                            cli.dir + "/s";
  ASSERT_EQ(std::system((sweep + " > " + cli.dir + "/log 2>&1").c_str()), 0) << cli.log();
  EXPECT_EQ(cli.log().find("runs done"), std::string::npos) << cli.log();  // not a terminal: quiet
  SNAKESIM_REQUIRE_PACKAGE(std::system("command -v script > /dev/null 2>&1") == 0,
                           "script(1), for a terminal", "bsdutils");
  // script(1) runs the command on a pseudo-terminal.
  const int st =
      std::system(("script -qec '" + sweep + "' /dev/null > " + cli.dir + "/tty.log 2>&1").c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << Slurp(cli.dir + "/tty.log");
  EXPECT_NE(Slurp(cli.dir + "/tty.log").find("sweep: 4/4 runs done"), std::string::npos)
      << Slurp(cli.dir + "/tty.log");
}

}  // namespace
}  // namespace snakesim
