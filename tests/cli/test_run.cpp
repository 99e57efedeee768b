// `snakesim run` (the executable, tests/CMakeLists.txt): exit code 3 on divergence, 2 on bad input in the
// file or on the command line.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Diverging;
using test::SnakesimExe;
using test::TempDir;

// The executable: exit code 3 on divergence, 2 on bad input (command line or file).
TEST(CliRun, SnakesimRunExitCodes) {
  std::string exe;
  ASSERT_TRUE(SnakesimExe(&exe));
  const std::string dir = TempDir("cli");
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/diverging.json";
  std::ofstream(file) << Diverging().dump(2);
  const auto rc = [&](const std::string& args) {
    const int st = std::system((exe + " " + args + " > " + dir + "/log 2>&1").c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  EXPECT_EQ(rc("run " + file + " --out " + dir + "/out"), 3);
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/metrics.json"));
  EXPECT_EQ(rc("run " + file + " --duration 0.05 --out " + dir + "/out2"), 0);
  EXPECT_EQ(rc("run " + file + " --duration -1"), 2);  // CLI11's validation failure, mapped to 2
  EXPECT_EQ(rc("run " + file + " --duration nan"), 2);
  EXPECT_EQ(rc("run " + file + " --plant vortex"), 2);
  EXPECT_EQ(rc("run no_such_scenario"), 2);
  std::ofstream(dir + "/bad.json") << R"({"robot": {"n": 1}})";
  EXPECT_EQ(rc("run " + dir + "/bad.json"), 2);
}

}  // namespace
}  // namespace snakesim
