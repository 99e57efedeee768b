// Sweeps (io/sweep.h): the values, the generic dotted-key setter and its errors, and a small parallel sweep.
#include <gtest/gtest.h>

#include <sstream>

#include "batch/parallel.h"
#include "batch/sweep.h"
#include "io/json_reader.h"
#include "io/scenario_edit.h"
#include "io/scenario_file.h"

namespace snakesim {
namespace {

using nlohmann::json;

TEST(Sweep, ValuesIncludeBothEndsWithoutRoundingDrift) {
  const std::vector<double> v = SweepValues(0.01, 0.15, 0.005);
  ASSERT_EQ(v.size(), 29u);
  EXPECT_EQ(v.front(), 0.01);
  EXPECT_EQ(v[28], 0.15);
  EXPECT_EQ(v[27], 0.145);
  EXPECT_EQ(SweepValues(1., 1., 0.1).size(), 1u);
  EXPECT_THROW(SweepValues(0., 1., 0.), InputError);
  EXPECT_THROW(SweepValues(0., 1., -0.1), InputError);
  EXPECT_THROW(SweepValues(1., 0., 0.1), InputError);
}

TEST(Sweep, SetsAnyNumericKeyByItsDottedPath) {
  json d = json::parse(
      R"({"reference": {"type": "sine", "vx": 0.05}, "controller": {"gains": {"K_w2": [1, 2, 3]}}})");
  SetNumberAtPath(d, "reference.vx", 0.1, "f.json");
  EXPECT_EQ(d["reference"]["vx"], 0.1);
  SetNumberAtPath(d, "controller.gains.K_w2.2", 7., "f.json");
  EXPECT_EQ(d["controller"]["gains"]["K_w2"][2], 7.);
  SetNumberAtPath(d, "initial.theta_1", 3., "f.json");  // missing objects are created
  EXPECT_EQ(d["initial"]["theta_1"], 3.);
  // Whole values are written as integers, so that integer keys can be swept.
  json e = {{"seed", 1}};
  SetNumberAtPath(e, "seed", 4., "f.json");
  EXPECT_TRUE(e["seed"].is_number_integer());
  EXPECT_EQ(ParseScenario(e, "f.json").seed, 4u);
  SetNumberAtPath(e, "robot.n", 6., "f.json");
  EXPECT_EQ(ParseScenario(e, "f.json").robot.n, 6);

  auto message = [&d](const std::string& path) {
    try {
      SetNumberAtPath(d, path, 1., "f.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("reference.type").find("reference.type = \"sine\""), std::string::npos);
  EXPECT_NE(message("reference.vx.a").find("'reference.vx' is not an object"), std::string::npos);
  EXPECT_NE(message("controller.gains.K_w2.3").find("index 0..2"), std::string::npos);
  EXPECT_NE(message("controller.gains.K_w2.x").find("index"), std::string::npos);
  EXPECT_NE(message("reference..vx").find("empty part"), std::string::npos);
  EXPECT_NE(message("").find("empty key path"), std::string::npos);
  EXPECT_NE(message("reference").find("not a number"), std::string::npos);
}

TEST(Sweep, BadValuesAndUnknownKeysAreCaughtByTheScenarioParser) {
  const std::string file = std::string(SNAKESIM_SOURCE_DIR) + "/assets/scenarios/paper/case1_sine.json";
  const json doc = LoadScenarioJson(file);
  SweepOptions o;
  o.param = "reference.vx";
  o.values = {0.05, 0.};
  try {
    RunSweep(doc, file, o);
    ADD_FAILURE() << "vx = 0 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reference.vx"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sweeping reference.vx = 0"), std::string::npos) << e.what();
  }
  o.param = "reference.vxx";
  o.values = {0.05};
  EXPECT_THROW(RunSweep(doc, file, o), InputError);
}

TEST(Sweep, RunsInParallelAndWritesOneRowPerValue) {
  const std::string file = std::string(SNAKESIM_SOURCE_DIR) + "/assets/scenarios/paper/case1_sine.json";
  json doc = LoadScenarioJson(file);
  doc["duration"] = 2.;
  doc["plant"]["type"] = "model";
  SweepOptions o;
  o.param = "reference.vx";
  o.values = SweepValues(0.04, 0.06, 0.01);
  o.jobs = 2;
  int calls = 0;
  o.progress = [&calls](int, int) { ++calls; };
  const std::vector<SweepRow> rows = RunSweep(doc, file, o);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(calls, 3);
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].value, o.values[i]);
    EXPECT_EQ(rows[i].metrics.get("duration"), 2.);
    EXPECT_FALSE(rows[i].metrics.diverged);
  }
  // Different v_x, different runs: the reference moves faster.
  EXPECT_NE(rows[0].metrics.get("max_err_x"), rows[2].metrics.get("max_err_x"));
  const std::string csv = SweepCsv(o.param, rows);
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("reference.vx,duration,", 0), 0u) << header;
  for (const char* k : {",e_p,", ",e_o,", ",max_err_theta,", ",diverged,"})
    EXPECT_NE(header.find(k), std::string::npos) << k;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), std::count(header.begin(), header.end(), ','));
  }
  EXPECT_EQ(n, 3);
  std::getline(std::istringstream(csv.substr(header.size() + 1)), line);
  EXPECT_EQ(line.rfind("0.04,", 0), 0u) << line;
}

}  // namespace
}  // namespace snakesim
