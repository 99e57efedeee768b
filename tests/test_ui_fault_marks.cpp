// The viewport's failure marks (ui/fault_marks.h), rendered headless and compared with
// screenshots/fault_marks_3s.png (regenerate with SNAKESIM_UPDATE_SCREENSHOTS=1 and
// --gtest_filter='UiFaultMarks*'): the default scenario with one joint of each mode from t = 0 (2 free,
// 3 locked, 5 weak, 6 intermittent, 7 sensor frozen, 8 sensor bias), the joints section open with its
// "fail as" choice, at t = 3 s. Each mark's colour must be on the picture, and the legend of the marks.
#include <gtest/gtest.h>

#include "io/scenario_file.h"
#include "session/scene.h"
#include "tests/screenshot_check.h"
#include "ui/headless/render.h"

namespace snakesim::ui {
namespace {

// Pixels within 12 of (r, g, b) in every channel.
int MarkPixels(const Image& im, int r, int g, int b) {
  int n = 0;
  for (std::size_t i = 0; i + 3 < im.rgba.size(); i += 4)
    if (std::abs(im.rgba[i] - r) <= 12 && std::abs(im.rgba[i + 1] - g) <= 12 &&
        std::abs(im.rgba[i + 2] - b) <= 12)
      ++n;
  return n;
}

TEST(UiFaultMarks, EveryModeHasItsMarkAndTheLegend) {
  Scenario sc = LoadScenario(ResolveScenarioPath("default"));
  const FailureMode modes[] = {FailureMode::kFree,         FailureMode::kLocked,
                               FailureMode::kWeak,         FailureMode::kIntermittent,
                               FailureMode::kSensorFrozen, FailureMode::kSensorBias};
  const int joints[] = {1, 2, 4, 5, 6, 7};
  for (int k = 0; k < 6; ++k) {
    FailureSpec f;
    f.joint = joints[k];
    f.mode = modes[k];
    sc.failures.push_back(f);
  }
  Session s(sc);
  UiState ui;
  ui.fail_as.mode = FailureMode::kLocked;
  RenderOptions o;
  o.at = 3.;
  o.plots = false;
  o.open = {"joints"};
  std::string err;
  const Image im = RenderSession(s, ui, o, &err);
  ASSERT_FALSE(im.empty()) << err;
  const Scene scene = DescribeScene(s, SceneOptions{});
  for (int k = 0; k < 6; ++k)
    EXPECT_EQ(scene.fault[joints[k]], FaultCode(modes[k])) << "joint " << joints[k] + 1;
  // The marks' colours (ui/fault_marks.cpp): the free disc's red, the lock's steel, the weak amber, the
  // sensors' cyan; each covers a few dozen pixels at least (the legend repeats each mark once).
  EXPECT_GT(MarkPixels(im, 235, 50, 50), 60) << "free and intermittent red";
  EXPECT_GT(MarkPixels(im, 200, 205, 215), 30) << "the lock's bar";
  EXPECT_GT(MarkPixels(im, 245, 170, 40), 30) << "the weak joint's half dot";
  EXPECT_GT(MarkPixels(im, 80, 220, 240), 30) << "the sensors' outline and pupils";
  testing::ExpectMatchesReference("fault_marks_3s", im);
}

}  // namespace
}  // namespace snakesim::ui
