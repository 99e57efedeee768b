#pragma once
// Helpers shared by the test files: a file read whole, a fresh scratch directory, a scenario's paper
// figure, the default robot of n links, the default scenario, Gaussian random matrices, scenario documents
// of the extreme settings, a controller that records its gains, GLFW's gamepad state, and the snakesim
// executable that ctest names. Header-only (inline), so that the test files can be compiled one by one or
// together (the unity build of snakesim_tests, tests/CMakeLists.txt); the names here are the test files'
// too, so no test file defines one of its own.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "session/gamepad.h"
#include "session/session.h"
#include "sim/controller.h"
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

// The shipped default scenario (assets/scenarios/default.json).
inline Scenario Default() { return LoadScenario(ResolveScenarioPath("default")); }

// The row of s's record that holds control step `step` (-1 if none: the record keeps a row every
// SessionOptions::record_period).
inline long RowOfStep(const Session& s, long step) {
  std::vector<double> v(static_cast<std::size_t>(TraceWidth(s.scenario().robot.n)));
  for (long lo = s.first_row(), hi = s.rows(); lo < hi;) {
    const long mid = lo + (hi - lo) / 2;
    long k = -1;
    if (!s.read_record(mid, v.data(), &k)) return -1;
    if (k == step) return mid;
    if (k < step)
      lo = mid + 1;
    else
      hi = mid;
  }
  return -1;
}

// An r × c matrix of independent standard normal entries, filled column by column from rng.
inline Eigen::MatrixXd GaussianMatrix(int r, int c, std::mt19937& rng) {
  std::normal_distribution<double> g(0., 1.);
  Eigen::MatrixXd M(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) M(i, j) = g(rng);
  return M;
}

inline Eigen::VectorXd RandomVector(int r, std::mt19937& rng) { return GaussianMatrix(r, 1, rng); }

// A cost-descent scenario (paper gains, serpenoid start, straight reference) with the given overrides.
inline nlohmann::json Doc(int n, const std::string& plant, double dt, double duration) {
  return nlohmann::json{{"duration", duration},
                        {"robot", {{"n", n}}},
                        {"plant", {{"type", plant}, {"dt", dt}}},
                        {"controller", {{"type", "cost_descent"}}},
                        {"initial", {{"shape", "serpenoid"}}},
                        {"reference", {{"type", "straight"}, {"speed", 0.1}}}};
}

// K_w1 = 300 (150 times the paper's) on the model plant at a 10 ms step: tracks for a while, then explodes.
inline nlohmann::json Diverging(const std::string& plant = "model", double k = 300.) {
  nlohmann::json d = Doc(10, plant, 0.01, 5.);
  d["controller"]["gains"] = {{"K_w1", {k, k, k}}};
  return d;
}

// A controller that records the gains it computed with; with nan set, its first torque is NaN.
class RecordingController : public Controller {
 public:
  const ControlOutput& compute(double, const State& x, const RefSample&, const KnownFaults&) override {
    used = g_;
    o_.tau = Eigen::VectorXd::Zero(x.links() - 1);
    if (nan) o_.tau(0) = std::numeric_limits<double>::quiet_NaN();
    return o_;
  }
  std::string name() const override { return "recording"; }
  void set_gains(const ControllerGains& g) override { g_ = g; }
  std::optional<ControllerGains> gains() const override { return g_; }
  ControllerGains g_, used;
  bool nan = false;
  ControlOutput o_;
};

// GLFW's gamepad state as glfwGetGamepadState fills it: 6 axes, 15 buttons.
struct PadState {
  float axes[gamepad::kAxes] = {0, 0, 0, 0, -1, -1};  // triggers rest at −1
  unsigned char buttons[gamepad::kButtons] = {};
};

// The snakesim executable, whose path ctest passes in SNAKESIM_EXE (tests/CMakeLists.txt): a failure that
// says so when the variable is not set (the test binary was run by hand) or the file is not there.
inline ::testing::AssertionResult SnakesimExe(std::string* exe) {
  const char* env = std::getenv("SNAKESIM_EXE");
  if (env == nullptr || *env == '\0')
    return ::testing::AssertionFailure() << "SNAKESIM_EXE is not set: run this test through ctest, which "
                                            "sets it to the snakesim executable's path, or set it by hand";
  if (!std::filesystem::exists(env))
    return ::testing::AssertionFailure()
           << "SNAKESIM_EXE = " << env << " does not exist: build the snakesim target";
  *exe = env;
  return ::testing::AssertionSuccess();
}

}  // namespace snakesim::test
