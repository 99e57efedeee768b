// `snakesim soak` (the executable, tests/CMakeLists.txt), briefly: events every simulated second, all kinds,
// and a clean pass.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::SnakesimExe;
using test::TempDir;

TEST(CliSoak, SoakSmoke) {
  std::string exe;
  ASSERT_TRUE(SnakesimExe(&exe));
  const std::string log = TempDir("soak") + ".log";
  const int st = std::system((exe + " soak --sim-hours 0.005 --event-period 1 > " + log + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream out;
  out << in.rdbuf();
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << out.str();
  EXPECT_NE(out.str().find("soak passed"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("non-finite values: 0"), std::string::npos) << out.str();
  EXPECT_EQ(out.str().find("events: 0 joint failures"), std::string::npos) << out.str();
}

}  // namespace
}  // namespace snakesim
