#pragma once
// Helpers shared by the test files: a file read whole, a fresh scratch directory, a scenario's paper
// figure, the default robot of n links. Header-only (inline), so that the test files can be compiled one
// by one or together (the unity build of snakesim_tests, tests/CMakeLists.txt).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/robot.h"
#include "sim/scenario.h"

namespace snakesim::test {

// The whole file at path ("" if it cannot be read).
inline std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A path in the temporary directory, removed if it exists, unique to the name and this process (ctest
// runs the tests of both builds and of several cases at once): TMP/snakesim_test_<name>_<pid>.
inline std::string TempDir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("snakesim_test_" + name + "_" + std::to_string(static_cast<long>(::getpid())));
  std::filesystem::remove_all(p);
  return p.string();
}

// The figure `key` the paper gives for scenario s (its "paper" block); a test failure if there is none.
inline double PaperFigure(const Scenario& s, const std::string& key) {
  for (const auto& [k, v] : s.paper)
    if (k == key) return v;
  ADD_FAILURE() << s.name << " has no paper figure " << key;
  return 0.;
}

// The default robot (paper Table I) with n links.
inline RobotParams Robot(int n) {
  RobotParams r;
  r.n = n;
  return r;
}

}  // namespace snakesim::test
