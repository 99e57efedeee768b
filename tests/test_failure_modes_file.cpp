// Failure modes in scenario files (io/scenario_file.cpp ReadFailures, io/scenario_json.cpp): every key of
// every mode read, ranges checked, a key of one mode refused on another (naming the key and both modes), an
// unknown key or mode with "did you mean", `angle` only with at = 0, and the entries written back by
// ScenarioToJson so that a file round-trips to the same Scenario.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "io/scenario_file.h"
#include "io/scenario_json.h"
#include "sim/enum_table.h"
#include "sim/simulation.h"

namespace snakesim {
namespace {

std::string FmParseError(const nlohmann::json& failures) {
  try {
    ParseScenario(nlohmann::json{{"robot", {{"n", 6}}}, {"failures", failures}}, "modes.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FailureModesFile, EveryModeAndKeyIsRead) {
  const nlohmann::json doc = {
      {"robot", {{"n", 8}}},
      {"failures",
       {{{"joint", 1}},
        {{"joint", 2}, {"at", 0}, {"mode", "locked"}, {"angle", 0.3}},
        {{"joint", 3}, {"at", 4}, {"mode", "locked"}, {"release", true}, {"release_after", 2.5}},
        {{"joint", 4},
         {"at", 1},
         {"until", 9},
         {"mode", "weak"},
         {"torque_scale", 0.5},
         {"torque_limit", 0.2}},
        {{"joint", 5}, {"at", 2}, {"mode", "intermittent"}, {"on", 0.5}, {"off", 1.5}},
        {{"joint", 6}, {"at", 3}, {"mode", "sensor_frozen"}},
        {{"joint", 7}, {"at", 3}, {"mode", "sensor_bias"}, {"bias", -0.1}}}}};
  const Scenario s = ParseScenario(doc, "modes.json");
  ASSERT_EQ(s.failures.size(), 7u);
  EXPECT_EQ(s.failures[0].mode, FailureMode::kFree);
  EXPECT_EQ(s.failures[1].mode, FailureMode::kLocked);
  EXPECT_EQ(s.failures[1].angle, 0.3);
  EXPECT_FALSE(s.failures[1].release);
  EXPECT_TRUE(s.failures[2].release);
  EXPECT_EQ(s.failures[2].release_after, 2.5);
  EXPECT_TRUE(std::isnan(s.failures[2].angle));
  EXPECT_EQ(s.failures[3].mode, FailureMode::kWeak);
  EXPECT_EQ(s.failures[3].torque_scale, 0.5);
  EXPECT_EQ(s.failures[3].torque_limit, 0.2);
  EXPECT_EQ(s.failures[3].until, 9.);
  EXPECT_EQ(s.failures[4].mode, FailureMode::kIntermittent);
  EXPECT_EQ(s.failures[4].on, 0.5);
  EXPECT_EQ(s.failures[4].off, 1.5);
  EXPECT_EQ(s.failures[5].mode, FailureMode::kSensorFrozen);
  EXPECT_EQ(s.failures[6].mode, FailureMode::kSensorBias);
  EXPECT_EQ(s.failures[6].bias, -0.1);
  // Defaults of the issue: weak 0.3, intermittent 1 s / 2 s, bias 0.2 rad.
  const Scenario d = ParseScenario(nlohmann::json{{"failures",
                                                   {{{"joint", 1}, {"mode", "weak"}},
                                                    {{"joint", 2}, {"mode", "intermittent"}},
                                                    {{"joint", 3}, {"mode", "sensor_bias"}}}}},
                                   "d.json");
  EXPECT_EQ(d.failures[0].torque_scale, 0.3);
  EXPECT_TRUE(std::isinf(d.failures[0].torque_limit));
  EXPECT_EQ(d.failures[1].on, 1.);
  EXPECT_EQ(d.failures[1].off, 2.);
  EXPECT_EQ(d.failures[2].bias, 0.2);
  // A lock at a given angle from t = 0 starts the run at that angle.
  EXPECT_EQ(InitialStateOf(s).q(3 + 1), 0.3);

  // Written back and read again: the same entries.
  const nlohmann::json j = ScenarioToJson(s);
  const Scenario back = ParseScenario(j, "modes.json");
  EXPECT_EQ(ScenarioToJson(back), j);
  ASSERT_EQ(back.failures.size(), s.failures.size());
  for (std::size_t k = 0; k < s.failures.size(); ++k) {
    const FailureSpec &a = s.failures[k], &b = back.failures[k];
    EXPECT_EQ(a.mode, b.mode) << k;
    EXPECT_EQ(a.joint, b.joint) << k;
    EXPECT_EQ(a.at, b.at) << k;
    EXPECT_EQ(a.until, b.until) << k;
    EXPECT_TRUE(a.angle == b.angle || (std::isnan(a.angle) && std::isnan(b.angle))) << k;
    EXPECT_EQ(a.release, b.release) << k;
    EXPECT_EQ(a.release_after, b.release_after) << k;
    EXPECT_EQ(a.torque_scale, b.torque_scale) << k;
    EXPECT_EQ(a.torque_limit, b.torque_limit) << k;
    EXPECT_EQ(a.on, b.on) << k;
    EXPECT_EQ(a.off, b.off) << k;
    EXPECT_EQ(a.bias, b.bias) << k;
  }
  EXPECT_EQ(j["failures"][3]["mode"], "weak");
  EXPECT_FALSE(j["failures"][3].contains("bias")) << "only the mode's own keys are written";
}

TEST(FailureModesFile, BadEntriesAreRefusedNamingKeyAndValue) {
  std::string e = FmParseError({{{"joint", 2}, {"mode", "lockd"}}});
  EXPECT_NE(e.find("modes.json"), std::string::npos) << e;
  EXPECT_NE(e.find("failures[0].mode"), std::string::npos) << e;
  EXPECT_NE(e.find("locked"), std::string::npos) << e;
  e = FmParseError({{{"joint", 2}, {"mode", "locked"}, {"bias", 0.1}}});
  EXPECT_NE(e.find("failures[0].bias"), std::string::npos) << e;
  EXPECT_NE(e.find("'sensor_bias'"), std::string::npos) << e;
  EXPECT_NE(e.find("'locked'"), std::string::npos) << e;
  e = FmParseError({{{"joint", 2}, {"torque_scale", 0.5}}});  // the default mode is free
  EXPECT_NE(e.find("failures[0].torque_scale"), std::string::npos) << e;
  EXPECT_NE(e.find("'weak'"), std::string::npos) << e;
  EXPECT_NE(e.find("'free'"), std::string::npos) << e;
  e = FmParseError({{{"joint", 2}, {"mode", "weak"}, {"torque_scale", 1.5}}});
  EXPECT_NE(e.find("failures[0].torque_scale = 1.5"), std::string::npos) << e;
  e = FmParseError({{{"joint", 2}, {"mode", "weak"}, {"torque_limit", 0}}});
  EXPECT_NE(e.find("failures[0].torque_limit = 0"), std::string::npos) << e;
  e = FmParseError({{{"joint", 2}, {"mode", "intermittent"}, {"on", 0}}});
  EXPECT_NE(e.find("failures[0].on = 0"), std::string::npos) << e;
  e = FmParseError({{{"joint", 2}, {"mode", "intermittent"}, {"off", -1}}});
  EXPECT_NE(e.find("failures[0].off = -1"), std::string::npos) << e;
  e = FmParseError({{{"joint", 2}, {"mode", "sensor_bias"}, {"bias", 7}}});
  EXPECT_NE(e.find("failures[0].bias = 7"), std::string::npos) << e;
  e = FmParseError({{{"joint", 2}, {"at", 3}, {"mode", "locked"}, {"angle", 0.3}}});
  EXPECT_NE(e.find("failures[0].angle"), std::string::npos) << e;
  EXPECT_NE(e.find("needs at = 0"), std::string::npos) << e;
  e = FmParseError({{{"joint", 2}, {"mode", "locked"}, {"release_after", 2}}});
  EXPECT_NE(e.find("failures[0].release_after"), std::string::npos) << e;
  EXPECT_NE(e.find("release: true"), std::string::npos) << e;
  e = FmParseError({{{"joint", 2}, {"mode", "locked"}, {"release", true}, {"release_after", 0}}});
  EXPECT_NE(e.find("failures[0].release_after = 0"), std::string::npos) << e;
  e = FmParseError({{{"joint", 2}, {"mode", "sensor_frozen"}, {"frozen_at", 1}}});
  EXPECT_NE(e.find("unknown key 'failures[0].frozen_at'"), std::string::npos) << e;
  e = FmParseError({{{"joint", 2}, {"mode", "intermittent"}, {"of", 1}}});
  EXPECT_NE(e.find("did you mean 'failures[0].o"), std::string::npos) << e;
}

// One table per enum: the names the parser accepts are the ones the writer writes, for every value.
TEST(FailureModesFile, EnumTablesAreTheSpellings) {
  for (const EnumName<FailureMode>& m : FailureModes()) {
    EXPECT_EQ(ToString(m.value), std::string(m.name));
    EXPECT_EQ(*ValueOf(FailureModes(), m.name), m.value);
    EXPECT_GE(FaultCode(m.value), 1);
  }
  EXPECT_EQ(FaultCode(FailureMode::kFree), 1) << "a free-only trace keeps failed_i = 1";
  for (const EnumName<ControllerKind>& c : ControllerKinds()) {
    const Scenario s = ParseScenario(nlohmann::json{{"controller", {{"type", c.name}}}}, "c.json");
    EXPECT_EQ(s.controller, c.value);
    EXPECT_EQ(ScenarioToJson(s)["controller"]["type"], c.name);
  }
  for (const EnumName<ReferenceKind>& r : ReferenceKinds()) {
    const Scenario s = ParseScenario(nlohmann::json{{"reference", {{"type", r.name}}}}, "r.json");
    EXPECT_EQ(s.reference.kind, r.value);
    EXPECT_EQ(ScenarioToJson(s)["reference"]["type"], r.name);
  }
  for (const EnumName<EstimatorKind>& k : EstimatorKinds()) {
    const Scenario s = ParseScenario(nlohmann::json{{"estimator", {{"type", k.name}}}}, "e.json");
    EXPECT_EQ(s.estimator, k.value);
    EXPECT_EQ(ScenarioToJson(s)["estimator"]["type"], k.name);
  }
  for (const EnumName<PlantType>& p : PlantTypes()) {
    const Scenario s = ParseScenario(nlohmann::json{{"plant", {{"type", p.name}}}}, "p.json");
    EXPECT_EQ(s.plant.type, p.value);
    EXPECT_EQ(ScenarioToJson(s)["plant"]["type"], p.name);
  }
  for (const EnumName<InitialShape>& i : InitialShapes()) {
    nlohmann::json doc = {{"robot", {{"n", 3}}}, {"initial", {{"shape", i.name}}}};
    if (i.value == InitialShape::kExplicit) doc["initial"]["phi"] = {0.1, 0.2};
    const Scenario s = ParseScenario(doc, "i.json");
    EXPECT_EQ(s.initial.shape, i.value);
    EXPECT_EQ(ScenarioToJson(s)["initial"]["shape"], i.name);
  }
}

}  // namespace
}  // namespace snakesim
