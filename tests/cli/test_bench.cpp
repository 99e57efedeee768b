// `snakesim bench --quick` (the executable, tests/CMakeLists.txt): a smoke run that every figure of issue 7
// is produced under its JSON key. No timing is checked here (targets are for the bench, never for a timed
// unit test).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::SnakesimExe;

TEST(CliBench, QuickRunWritesEveryFigure) {
  std::string exe;
  ASSERT_TRUE(SnakesimExe(&exe));
  // Per process: other checkouts on the machine run this test at the same time.
  const auto dir =
      std::filesystem::temp_directory_path() / ("snakesim_bench_quick_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string json = (dir / "bench.json").string(), log = (dir / "bench.log").string();
  const int st = std::system((exe + " bench --quick --json " + json + " > " + log + " 2>&1").c_str());
  std::stringstream out;
  out << std::ifstream(log).rdbuf();
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << out.str();
  nlohmann::json j;
  std::ifstream(json) >> j;
  for (const char* part : {"plant_box2d", "plant_model", "controller", "ekf", "loop_truth", "loop_ekf"}) {
    for (int n : {5, 10, 20}) {
      const std::string key = "step_us." + std::string(part) + ".n" + std::to_string(n);
      ASSERT_TRUE(j.contains(key)) << key << "\n" << out.str();
      EXPECT_TRUE(j[key].is_number() && j[key].get<double>() > 0.) << key;
    }
    EXPECT_TRUE(j.contains("exponent." + std::string(part))) << part;
  }
  for (const char* key : {"rtf_case1_truth", "rtf_case3_ekf", "frame_ms_headless", "frame_ms_ui",
                          "trace_mb_100s.csv", "trace_mb_100s.h5", "run_wall_ratio_trace"}) {
    ASSERT_TRUE(j.contains(key)) << key << "\n" << out.str();
    EXPECT_TRUE(j[key].is_number() && j[key].get<double>() > 0.) << key << "\n" << out.str();
  }
  // The trace figures (bench/trace_bench.h): the h5 trace is smaller than the csv one, which is ~140 MB.
  EXPECT_LT(j["trace_mb_100s.h5"].get<double>(), j["trace_mb_100s.csv"].get<double>()) << out.str();
  EXPECT_GT(j["trace_mb_100s.csv"].get<double>(), 50.) << out.str();
  EXPECT_NE(out.str().find("run_wall_ratio_trace"), std::string::npos);
  // The Python module's step (bench/python_bench.h), with its target beside it; null where it is not built.
  ASSERT_TRUE(j.contains("py_step_us")) << out.str();
#ifdef SNAKESIM_PYTHON_BUILT
  EXPECT_TRUE(j["py_step_us"].is_number() && j["py_step_us"].get<double>() > 0.) << out.str();
  EXPECT_NE(out.str().find("py_step_us"), std::string::npos);
#else
  EXPECT_TRUE(j["py_step_us"].is_null()) << out.str();
#endif
  // --quick does not run `snakesim reproduce` (minutes): the key is there, null, and the table says why.
  ASSERT_TRUE(j.contains("reproduce_s"));
  EXPECT_TRUE(j["reproduce_s"].is_null());
  EXPECT_NE(out.str().find("not run (--quick"), std::string::npos) << out.str();
}

}  // namespace
}  // namespace snakesim
