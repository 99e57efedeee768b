// `snakesim --width 800 --height 500` (no subcommand) sets the window's size as `gui --width` does: the
// options exist on the top level (a bad value is CLI11's range error naming the option, not "arguments
// were not expected"). Without a display it runs the default scenario headless, which takes a while, so
// only the parsing is checked here; tests/e2e_window_ux.sh opens windows of those sizes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/test_support.h"

namespace snakesim {
namespace {

TEST(CliWindowOptions, TopLevelWidthAndHeightAreAccepted) {
  std::string exe;
  ASSERT_TRUE(test::SnakesimExe(&exe));
  const std::string dir = test::TempDir("cli_window");
  std::filesystem::create_directories(dir);
  const auto run = [&](const std::string& args, std::string* out) {
    const int st = std::system((exe + " " + args + " > " + dir + "/log 2>&1").c_str());
    *out = test::Slurp(dir + "/log");
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  std::string out;
  EXPECT_EQ(run("--width 99999", &out), 2);  // a usage error (README)
  EXPECT_NE(out.find("--width: Value 99999 not in range"), std::string::npos) << out;
  EXPECT_EQ(run("--height -5", &out), 2);  // a usage error (README)
  EXPECT_NE(out.find("--height"), std::string::npos) << out;
  EXPECT_EQ(out.find("not expected"), std::string::npos) << out;
  EXPECT_EQ(run("--width 800 --height 500 --help", &out), 0);
  EXPECT_NE(out.find("--width"), std::string::npos) << out;
  // gui --width still works, and is separate from the top-level option.
  EXPECT_EQ(run("gui --width 99999", &out), 2);  // a usage error (README)
  EXPECT_NE(out.find("--width: Value 99999 not in range"), std::string::npos) << out;
}

}  // namespace
}  // namespace snakesim
