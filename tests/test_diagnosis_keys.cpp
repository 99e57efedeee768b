// The scenario's `diagnosis` block (docs/scenarios.md): read, validated with messages that name the file, the
// key and the value, written back; and the diagnosis metrics (sim/diagnosis_metrics.h) on hand-made rows.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/input_error.h"
#include "io/scenario_file.h"
#include "io/scenario_json.h"
#include "sim/diagnosis_metrics.h"
#include "sim/metrics.h"

namespace snakesim {
namespace {

using nlohmann::json;

json DiagBase() {
  return json::parse(R"({"controller": {"type": "cost_descent"}, "reference": {"type": "right_turn"},
                         "estimator": {"type": "ekf"}})");
}

void ExpectDiagnosisError(const json& patch, const std::vector<std::string>& names) {
  json j = DiagBase();
  j.merge_patch(patch);
  try {
    ParseScenario(j, "tests/diag.json");
    ADD_FAILURE() << "accepted: " << patch.dump();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("tests/diag.json"), std::string::npos) << msg;
    for (const std::string& n : names)
      EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
  }
}

TEST(DiagnosisKeys, AreReadValidatedAndWrittenBack) {
  const Scenario d = ParseScenario(DiagBase(), "tests/diag.json");
  EXPECT_EQ(d.diagnosis.detector, DetectorKind::kOracle);
  EXPECT_EQ(d.diagnosis.on_detect, OnDetect::kCutPower);
  EXPECT_FALSE(d.diagnosis.status_words);
  EXPECT_FALSE(ScenarioToJson(d).contains("diagnosis"))
      << "the default block is not written (documents unchanged)";

  json j = DiagBase();
  j["diagnosis"] = json::parse(
      R"({"detector": "residual", "on_detect": "adapt", "status_words": true, "threshold": 12.5, "dwell": 0.2,
          "nis_window": 3, "settle": 0.25, "locked_threshold": 300,
          "locked_dwell": 0.7})");
  const Scenario s = ParseScenario(j, "tests/diag.json");
  EXPECT_EQ(s.diagnosis.detector, DetectorKind::kResidual);
  EXPECT_EQ(s.diagnosis.on_detect, OnDetect::kAdapt);
  EXPECT_TRUE(s.diagnosis.status_words);
  EXPECT_EQ(s.diagnosis.threshold, 12.5);
  EXPECT_EQ(s.diagnosis.dwell, 0.2);
  EXPECT_EQ(s.diagnosis.settle, 0.25);
  EXPECT_EQ(s.diagnosis.locked_threshold, 300.);
  EXPECT_EQ(s.diagnosis.locked_dwell, 0.7);
  EXPECT_EQ(s.diagnosis.nis_window, 3.);
  const json back = ScenarioToJson(s);
  ASSERT_TRUE(back.contains("diagnosis"));
  EXPECT_EQ(back["diagnosis"], j["diagnosis"]);
  const Scenario again = ParseScenario(back, "tests/back.json");
  EXPECT_EQ(ScenarioToJson(again), back);

  ExpectDiagnosisError({{"diagnosis", {{"detector", "magic"}}}}, {"diagnosis.detector", "magic", "residual"});
  ExpectDiagnosisError({{"diagnosis", {{"on_detect", "panic"}}}},
                       {"diagnosis.on_detect", "cut_power", "adapt"});
  ExpectDiagnosisError({{"diagnosis", {{"treshold", 3}}}}, {"diagnosis.treshold", "threshold"});
  ExpectDiagnosisError({{"diagnosis", {{"threshold", 0}}}}, {"diagnosis.threshold", "0"});
  ExpectDiagnosisError({{"diagnosis", {{"dwell", -1}}}}, {"diagnosis.dwell", "-1"});
  ExpectDiagnosisError({{"diagnosis", {{"settle", -0.5}}}}, {"diagnosis.settle", "-0.5"});
  ExpectDiagnosisError({{"diagnosis", {{"locked_threshold", 0}}}}, {"diagnosis.locked_threshold", "0"});
  ExpectDiagnosisError({{"diagnosis", {{"status_words", "yes"}}}}, {"diagnosis.status_words"});
  ExpectDiagnosisError({{"diagnosis", {{"detector", "residual"}}}, {"estimator", {{"type", "truth"}}}},
                       {"diagnosis.detector", "estimator.type", "ekf"});
  ExpectDiagnosisError(
      {{"diagnosis", {{"detector", "residual"}}}, {"estimator", {{"covariance_update", "joseph"}}}},
      {"diagnosis.detector", "covariance_update"});
}

// Rows at 1 s steps: joint 2 fails at t = 3, is declared at t = 5; joint 1 is declared (healthy) at t = 1.
TEST(DiagnosisKeys, MetricsFromTheRows) {
  DiagnosisMetricsAccumulator a;
  for (int k = 0; k < 10; ++k) {
    const double t = k;
    JointMask failed = {false, k >= 3, false}, known = {k >= 1, k >= 5, false};
    a.add(t, failed, known, {k >= 1 ? 1 : 0, k >= 5 ? 2 : 0, 0}, k >= 3 ? 2. : 1., k == 4 ? 7. : 1.);
  }
  Metrics m;
  a.finish(10., m);
  EXPECT_EQ(m.get("detect_delay"), 2.);
  EXPECT_EQ(m.get("detected_joint"), 2.);
  EXPECT_EQ(m.get("detected_mode"), 2.) << "declared locked";
  EXPECT_EQ(m.get("false_alarms"), 1.);
  EXPECT_EQ(m.get("first_false_alarm"), 1.);
  EXPECT_EQ(m.get("time_undetected"), 2.);  // [3, 5)
  EXPECT_EQ(m.get("max_detector_statistic"), 7.);

  DiagnosisMetricsAccumulator healthy;
  for (int k = 0; k < 5; ++k) healthy.add(k, JointMask(3, false), JointMask(3, false), {}, 1., NAN);
  Metrics h;
  healthy.finish(5., h);
  EXPECT_TRUE(std::isnan(h.get("detect_delay")));
  EXPECT_TRUE(std::isnan(h.get("detected_joint")));
  EXPECT_EQ(h.get("false_alarms"), 0.);
  EXPECT_TRUE(std::isnan(h.get("first_false_alarm")));
  EXPECT_EQ(h.get("time_undetected"), 0.);
  EXPECT_TRUE(std::isnan(h.get("max_detector_statistic")));
}

}  // namespace
}  // namespace snakesim
