#pragma once
// Runs the snakesim executable (SNAKESIM_EXE, from CTest) with its output into DIR/log, for the CLI tests.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/test_support.h"

namespace snakesim::test {

struct Cli {
  std::string exe, dir;
  // The exit status of `exe args` (-1 when it did not exit), its stdout and stderr into dir/log.
  int operator()(const std::string& args) const {
    const int st = std::system((exe + " " + args + " > " + dir + "/log 2>&1").c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  std::string log() const { return Slurp(dir + "/log"); }
};

// A runner in a fresh temporary directory `name`; fails the test when SNAKESIM_EXE is not set.
inline Cli MakeCli(const std::string& name) {
  Cli c;
  EXPECT_TRUE(SnakesimExe(&c.exe));
  c.dir = TempDir(name);
  std::filesystem::create_directories(c.dir);
  return c;
}

}  // namespace snakesim::test
