// Scripted sessions (ui/script.h) replayed headless: the click-to-fail script fails joint 5 (state) and
// draws it failed (pixels); the steering script turns the reference and the head left; both match their
// reference screenshots; bad scripts are rejected with FILE:LINE.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/json_reader.h"
#include "io/scenario_file.h"
#include "session/commands.h"
#include "tests/screenshot_check.h"
#include "ui/headless/script_run.h"

namespace snakesim::ui {
namespace {

struct Replay {
  explicit Replay(const std::string& name)
      : script(LoadScript(std::string(SNAKESIM_SOURCE_DIR) + "/tests/scripts/" + name + ".txt")),
        session(LoadScenario(ResolveScenarioPath(script.scenario))) {
    ScriptRunOptions o;
    o.out_dir = std::string(SNAKESIM_BINARY_DIR) + "/script_" + name;
    result = RunScriptHeadless(script, session, ui, o);
  }
  // The head pose logged at the first sample at or after t.
  Eigen::Vector3d head_at(double t) const {
    const History& h = session.history();
    const std::size_t i = std::min(h.first_at_or_after(t), h.size() - 1);
    return Eigen::Vector3d(h.x_h[i], h.y_h[i], h.theta_h[i]);
  }
  Script script;
  Session session;
  UiState ui;
  ScriptRunResult result;
};

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

// Pixels within 12 % of the failed joint's red in a (2r+1)² box around p.
int RedPixelsAround(const Image& im, Eigen::Vector2d p, int r) {
  int n = 0;
  for (int y = static_cast<int>(p.y()) - r; y <= static_cast<int>(p.y()) + r; ++y)
    for (int x = static_cast<int>(p.x()) - r; x <= static_cast<int>(p.x()) + r; ++x) {
      if (x < 0 || y < 0 || x >= im.width || y >= im.height) continue;
      const unsigned char* c = &im.rgba[(static_cast<std::size_t>(y) * im.width + x) * 4];
      if (std::abs(c[0] - 235) < 31 && std::abs(c[1] - 50) < 31 && std::abs(c[2] - 50) < 31) ++n;
    }
  return n;
}

TEST(UiScript, ClickToFailFailsTheJointAndDrawsItFailed) {
  Replay r("click_fail");
  ASSERT_EQ(r.result.error, "");
  ASSERT_EQ(r.result.screenshots.size(), 1u);
  EXPECT_TRUE(r.session.sim().failed()[4]);
  EXPECT_TRUE(r.session.sim().last_row().failed[4]);
  for (int j = 0; j < 9; ++j) {
    if (j == 4) continue;
    EXPECT_FALSE(r.session.sim().failed()[j]) << "joint " << j + 1;
  }
  // The robot kept moving after the failure (clicked at t = 2.2 s while paused, resumed at 2.4 s).
  const double moved = (r.head_at(3.5).head<2>() - r.head_at(2.0).head<2>()).norm();
  EXPECT_GT(moved, 0.02) << "head moved " << moved << " m after joint 5 failed";
  // Pixels: the joint is drawn red where it is (the last frame's positions, one step after the shot).
  const Image im = LoadPng(r.result.screenshots[0]);
  ASSERT_FALSE(im.empty());
  const Eigen::Vector2d p = JointScreenPositions(r.ui.view, r.session)[4];
  EXPECT_GT(RedPixelsAround(im, p, 9), 25) << "around (" << p.transpose() << ")";
  EXPECT_LT(RedPixelsAround(im, JointScreenPositions(r.ui.view, r.session)[1], 6), 5);  // joint 2 is not
  testing::ExpectMatchesReference("script_click_fail", im);
}

TEST(UiScript, SteeringLeftTurnsTheReferenceAndTheHeadLeft) {
  Replay r("steer_left");
  ASSERT_EQ(r.result.error, "");
  EXPECT_EQ(r.session.reference_mode(), ReferenceMode::kOperator);
  EXPECT_EQ(r.session.operator_command().turn_rate, 0.);  // decayed after the key was released
  const History& h = r.session.history();
  const std::size_t i0 = h.first_at_or_after(1.0), i1 = h.size() - 1;
  const double ref_turn = h.thetar[i1] - h.thetar[i0];
  EXPECT_GT(ref_turn, 0.8) << "the reference heading turned " << ref_turn << " rad";
  // The head's heading, averaged over a serpenoid period (π s), turned left too.
  auto mean_heading = [&](double t0, double t1) {
    double sum = 0.;
    int n = 0;
    for (std::size_t i = h.first_at_or_after(t0); i < h.size() && h.t[i] < t1; ++i) sum += h.theta_h[i], ++n;
    return sum / std::max(1, n);
  };
  const double head_turn = mean_heading(6. - M_PI, 6.) - mean_heading(0., 1.);
  EXPECT_GT(head_turn, 0.4) << "the head's mean heading turned " << head_turn << " rad";
  ASSERT_EQ(r.result.screenshots.size(), 1u);
  testing::ExpectMatchesReference("script_steer_left", LoadPng(r.result.screenshots[0]));
}

TEST(UiScript, AFailureScheduledFromTheJointsPanelFiresAtItsTime) {
  Replay r("schedule_fail");
  ASSERT_EQ(r.result.error, "");
  // The panel's add button posted it: joint 3 at 1.5 s, fired.
  ASSERT_EQ(r.session.schedule().size(), 1u);
  EXPECT_EQ(r.session.schedule()[0].joint, 2);
  EXPECT_DOUBLE_EQ(r.session.schedule()[0].at, 1.5);
  EXPECT_TRUE(r.session.schedule()[0].done);
  EXPECT_TRUE(r.session.sim().failed()[2]);
  // In the trace: active before 1.5 s, failed from the first control step at or after it.
  std::ifstream in(r.result.trace_path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> head = SplitCsv(line);
  const auto col = std::find(head.begin(), head.end(), "failed_3") - head.begin();
  ASSERT_LT(col, static_cast<long>(head.size()));
  double first_failed = -1.;
  while (std::getline(in, line)) {
    const std::vector<std::string> row = SplitCsv(line);
    if (row[col] == "1" && first_failed < 0.) first_failed = std::stod(row[0]);
    if (first_failed >= 0.) {
      EXPECT_EQ(row[col], "1") << line.substr(0, 20);
    }
  }
  EXPECT_NEAR(first_failed, 1.5, r.session.control_dt() + 1e-9);
  // A widget that is not on screen is an error naming the line and the widgets that are.
  Session s(LoadScenario(ResolveScenarioPath("default")));
  UiState ui;
  try {
    RunScriptHeadless(ParseScript("0.1 click_widget gains.paper_defaults\n", "x.txt"), s, ui, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.txt:1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("joints.schedule_add"), std::string::npos) << e.what();
  }
}

TEST(UiScript, BadScriptsNameTheFileAndLine) {
  EXPECT_THROW(ParseScript("1.0 jump\n", "x.txt"), InputError);
  try {
    ParseScript("# ok\n1.0 key space\n2.0 click 10\n", "x.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.txt:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseScript("1.0 key nosuchkey\n", "x.txt"), InputError);
  const Script s = ParseScript("scenario case1_sine\n2 pause\n1 key space # play\n", "x.txt");
  EXPECT_EQ(s.scenario, "case1_sine");
  ASSERT_EQ(s.actions.size(), 2u);
  EXPECT_EQ(s.actions[0].verb, "key");  // sorted by time
}

}  // namespace
}  // namespace snakesim::ui
