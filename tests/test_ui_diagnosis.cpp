// The Diagnosis section of the control panel (ui/panels_diagnosis.cpp) and the viewport's marks of a failure
// the controller has not yet detected (amber) against a detected one (red): rendered headless and compared
// with screenshots/diagnosis_suspect.png; the detector's state at that instant is asserted too.
#include <gtest/gtest.h>

#include "io/assets.h"
#include "io/scenario_file.h"
#include "session/scene.h"
#include "tests/screenshot_check.h"
#include "ui/headless/render.h"

namespace snakesim::ui {
namespace {

TEST(UiDiagnosis, PanelShowsTheHypothesesConverging) {
  Scenario sc = LoadScenario(ResolveScenarioPath("case2_right_turn"));
  sc.plant.type = PlantType::kModel;
  sc.diagnosis.detector = DetectorKind::kResidual;
  FailureSpec f;  // joint 5 free at t = 5 s
  f.joint = 4;
  f.at = 5.;
  sc.failures = {f};
  Session s(sc);
  UiState ui;
  RenderOptions o;
  o.at = 5.05;  // the statistic is over its threshold, the dwell not yet over: failed, not yet detected
  o.open = {"diagnosis"};
  o.plots = false;
  std::string err;
  const Image im = RenderSession(s, ui, o, &err);
  ASSERT_FALSE(im.empty()) << err;
  const ResidualDetector* det = s.sim().detector();
  ASSERT_NE(det, nullptr);
  EXPECT_EQ(det->state(), DiagnosisState::kSuspect);
  EXPECT_GT(det->probabilities()(5), 0.5) << "p_free_5";
  EXPECT_LT(det->probabilities()(0), 0.5) << "p_healthy";
  EXPECT_TRUE(s.sim().failed()[4]);
  EXPECT_FALSE(s.sim().last_row().known[4]) << "not yet declared";
  const Scene scene = DescribeScene(s, SceneOptions{});
  EXPECT_TRUE(scene.failed[4]);
  EXPECT_FALSE(scene.known[4]) << "drawn as an undetected failure";
  testing::ExpectMatchesReference("diagnosis_suspect", im);
  // A tenth of a second later the dwell is over: joint 5 declared, drawn as a detected failure.
  while (s.sim().time() < 5.2) ASSERT_TRUE(s.step());
  EXPECT_TRUE(s.sim().last_row().known[4]);
  EXPECT_TRUE(DescribeScene(s, SceneOptions{}).known[4]);
}

}  // namespace
}  // namespace snakesim::ui
