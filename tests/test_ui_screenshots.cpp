// Screenshot tests: the UI rendered headless (OSMesa, the window's frame function) and compared with the
// reference images in screenshots/.
//   A pixel differs when a channel differs by more than kThreshold (of 255); a test passes when at most
//   kMaxFraction of the pixels differ. The measured difference is printed either way; on failure the new
//   image and a diff image (differing pixels red) are written to BUILD/screenshots/.
// Regenerate the references deliberately (after a change that is meant to change the pictures) with
//   SNAKESIM_UPDATE_SCREENSHOTS=1 ./build/tests/snakesim_tests --gtest_filter='UiScreenshot*'
// and look at them before committing. Rendering is deterministic for one Mesa build; another driver
// (softpipe) differs by a few % of pixels (stack.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "io/scenario_file.h"
#include "ui/headless/render.h"

namespace snakesim::ui {
namespace {

constexpr int kThreshold = 24;
constexpr double kMaxFraction = 0.005;

// Renders and compares; returns the session for further checks.
void CheckScreenshot(const std::string& name, Session& s, UiState& ui, const RenderOptions& o) {
  std::string err;
  const Image im = RenderSession(s, ui, o, &err);
  ASSERT_FALSE(im.empty()) << err;
  const std::string ref_path = std::string(SNAKESIM_SOURCE_DIR) + "/screenshots/" + name + ".png";
  const std::string out_dir = std::string(SNAKESIM_BINARY_DIR) + "/screenshots";
  std::filesystem::create_directories(out_dir);
  const char* update = std::getenv("SNAKESIM_UPDATE_SCREENSHOTS");
  if (update && *update && std::string(update) != "0") {
    ASSERT_EQ(SavePng(ref_path, im), "");
    std::cout << "[ screenshot ] wrote the reference " << ref_path << "\n";
    return;
  }
  const Image ref = LoadPng(ref_path);
  if (ref.empty()) {
    SavePng(out_dir + "/" + name + ".new.png", im);
    FAIL() << "no reference " << ref_path << " (the new image is " << out_dir << "/" << name
           << ".new.png; SNAKESIM_UPDATE_SCREENSHOTS=1 writes the references)";
  }
  const ImageDiff d = CompareImages(ref, im, kThreshold);
  ASSERT_TRUE(d.same_size) << name << ": reference " << ref.width << "x" << ref.height << ", rendered "
                           << im.width << "x" << im.height;
  std::cout << "[ screenshot ] " << name << ": " << d.differing << " pixels (" << 100. * d.fraction
            << " %) differ by more than " << kThreshold << "; largest channel difference " << d.max_delta
            << "; allowed " << 100. * kMaxFraction << " %\n";
  if (d.fraction > kMaxFraction) {
    SavePng(out_dir + "/" + name + ".new.png", im);
    SavePng(out_dir + "/" + name + ".diff.png", d.diff);
    ADD_FAILURE() << name << ": " << 100. * d.fraction << " % of the pixels differ (allowed "
                  << 100. * kMaxFraction << " %); see " << out_dir << "/" << name << ".new.png and .diff.png";
  }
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

}  // namespace
}  // namespace snakesim::ui
