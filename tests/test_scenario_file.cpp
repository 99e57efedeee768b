// Scenario files (io/scenario_file.h): errors that name the file, the key and the value, malformed JSON,
// and every shipped scenario parses.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "io/scenario_file.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::TempDir;

// Parse a scenario from text; return the error message ("" if it parsed).
std::string ParseError(const std::string& text) {
  try {
    ParseScenario(nlohmann::json::parse(text), "bad.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioFile, ErrorsNameFileKeyAndValue) {
  EXPECT_EQ(ParseError(R"({"robot": {"n": 5}})"), "");
  std::string e = ParseError(R"({"robot": {"n": 1}})");
  EXPECT_NE(e.find("bad.json"), std::string::npos) << e;
  EXPECT_NE(e.find("robot.n = 1"), std::string::npos) << e;
  e = ParseError(R"({"robot": {"mas": 0.2}})");
  EXPECT_NE(e.find("unknown key 'robot.mas'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'robot.mass'"), std::string::npos) << e;
  e = ParseError(R"({"plant": {"dt": -0.001}})");
  EXPECT_NE(e.find("plant.dt = -0.001"), std::string::npos) << e;
  e = ParseError(R"({"plant": {"type": "vortex"}})");
  EXPECT_NE(e.find("plant.type = \"vortex\""), std::string::npos) << e;
  EXPECT_NE(e.find("box2d, model"), std::string::npos) << e;
  e = ParseError(R"({"plant": {"friction": {"c_n": -1}}})");
  EXPECT_NE(e.find("plant.friction.c_n = -1"), std::string::npos) << e;
  e = ParseError(R"({"robot": {"n": 4}, "failures": [{"joint": 4}]})");
  EXPECT_NE(e.find("failures[0].joint = 4"), std::string::npos) << e;
  e = ParseError(R"({"initial": {"shape": "explicit", "phi": [0.1]}})");
  EXPECT_NE(e.find("initial.phi"), std::string::npos) << e;
  e = ParseError(R"({"plant": {"dt": 0.001}, "controller": {"period": 0.0015}})");
  EXPECT_NE(e.find("whole multiple"), std::string::npos) << e;
  e = ParseError(R"([1, 2])");
  EXPECT_NE(e.find("must be a JSON object"), std::string::npos) << e;
}

TEST(ScenarioFile, MalformedJsonNamesTheFile) {
  const std::string path = TempDir("malformed") + ".json";
  std::ofstream(path) << "{\"robot\": {\"n\": 10,}";
  try {
    LoadScenario(path);
    FAIL() << "accepted malformed JSON";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(ScenarioFile, EveryShippedScenarioParses) {
  const auto names = ListScenarios();
  EXPECT_GE(names.size(), 2u);
  for (const std::string& n : names) {
    EXPECT_NO_THROW(LoadScenario(ResolveScenarioPath(n))) << n;
  }
}

}  // namespace
}  // namespace snakesim
