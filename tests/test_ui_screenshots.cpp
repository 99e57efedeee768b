// Screenshot tests: the UI rendered headless (OSMesa, the window's frame function) and compared with the
// reference images in screenshots/.
//   A pixel differs when a channel differs by more than kThreshold (of 255); a test passes when at most
//   kMaxFraction of the pixels differ. The measured difference is printed either way; on failure the new
//   image and a diff image (differing pixels red) are written to BUILD/screenshots/.
// Regenerate the references deliberately (after a change that is meant to change the pictures) with
//   SNAKESIM_UPDATE_GOLDEN=1 ./build/tests/snakesim_tests
//   --gtest_filter='UiScreenshot*:UiScript*:UiFigure*'
// and look at them before committing. Rendering is deterministic for one Mesa build; another driver
// (softpipe) differs by a few % of pixels (docs/architecture.md, "The graphics stack on Debian 12").
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "io/scenario_file.h"
#include "session/scene.h"
#include "tests/screenshot_check.h"
#include "ui/headless/render.h"

namespace snakesim::ui {
namespace {

void CheckScreenshot(const std::string& name, Session& s, UiState& ui, const RenderOptions& o) {
  std::string err;
  const Image im = RenderSession(s, ui, o, &err);
  ASSERT_FALSE(im.empty()) << err;
  testing::ExpectMatchesReference(name, im);
}

Scenario Load(const std::string& name) { return LoadScenario(ResolveScenarioPath(name)); }

TEST(UiScreenshot, DefaultViewAtStart) {
  Session s(Load("default"));
  UiState ui;
  CheckScreenshot("default_start", s, ui, RenderOptions{});
}

TEST(UiScreenshot, Case2After20sWithJoint5Failed) {
  Session s(Load("case2_right_turn"));
  UiState ui;
  RenderOptions o;
  o.at = 20.;
  CheckScreenshot("case2_joint5_failed_20s", s, ui, o);
  EXPECT_TRUE(s.joint_failed(4));
}

TEST(UiScreenshot, SteeringSessionTurnsLeft) {
  Session s(Load("default"));
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(s.step());
  const double theta0 = s.sim().last_row().ref.w(2);
  s.use_operator(OperatorCommand{0.08, 0.5});  // what holding A and W does, as a command
  UiState ui;
  RenderOptions o;
  o.at = 5.;
  o.plot_tab = "tracking";
  CheckScreenshot("steering_left", s, ui, o);
  EXPECT_GT(s.sim().last_row().ref.w(2) - theta0, 1.5);  // 4 s at 0.5 rad/s, counter-clockwise
}

TEST(UiScreenshot, PlotsDuringTheSineCase) {
  Session s(Load("case1_sine"));
  UiState ui;
  RenderOptions o;
  o.at = 15.;
  o.toolbar = true, o.controls = false, o.plots = true;
  o.plot_tab = "tracking";
  CheckScreenshot("sine_plots_15s", s, ui, o);
}

TEST(UiScreenshot, HelpAndGainsPanels) {
  Session s(Load("default"));
  UiState ui;
  RenderOptions o;
  o.help = true;
  o.open = {"gains", "scenario"};
  CheckScreenshot("help_gains", s, ui, o);
}

// Pixels of the friction arrows' green (130, 230, 120 at 86 % over the dark ground) in a (2r+1)² box.
int FrictionPixels(const Image& im, int cx, int cy, int r) {
  int n = 0;
  for (int y = std::max(0, cy - r); y <= std::min(im.height - 1, cy + r); ++y)
    for (int x = std::max(0, cx - r); x <= std::min(im.width - 1, cx + r); ++x) {
      const unsigned char* c = &im.rgba[(static_cast<std::size_t>(y) * im.width + x) * 4];
      if (c[1] > 150 && c[1] - c[0] > 50 && c[1] - c[2] > 60) ++n;
    }
  return n;
}

TEST(UiScreenshot, FrictionArrowsStartAtEveryMovingLinkWhenAsked) {
  RenderOptions o;
  o.at = 3.;
  o.controls = false, o.plots = false;
  for (const bool on : {false, true}) {
    Session s(Load("default"));
    UiState ui;
    ui.view_options.show_friction = on;
    std::string err;
    const Image im = RenderSession(s, ui, o, &err);
    ASSERT_FALSE(im.empty()) << err;
    const int all = FrictionPixels(im, im.width / 2, im.height / 2, std::max(im.width, im.height));
    const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, s.sim().true_state());
    int links_with_arrows = 0;
    for (const LinkSegment& l : g.links) {
      const Eigen::Vector2d c = ui.view.to_screen(0.5 * (l.tail + l.head));
      if (FrictionPixels(im, static_cast<int>(c.x()), static_cast<int>(c.y()), 4) > 0) ++links_with_arrows;
    }
    std::cout << "[ friction   ] " << (on ? "on" : "off") << ": " << all << " arrow pixels, "
              << links_with_arrows << " of " << g.links.size() << " links with an arrow at their centre\n";
    if (!on) {
      EXPECT_EQ(all, 0);
      continue;
    }
    EXPECT_GT(all, 100);
    EXPECT_GE(links_with_arrows, static_cast<int>(g.links.size()) - 2);  // a link nearly at rest has none
  }
}

}  // namespace
}  // namespace snakesim::ui
