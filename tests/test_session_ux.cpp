// What a long live session must not lose (issue 13): exports in timestamped folders that never overwrite,
// with absolute paths; errors marked as errors; a reset after a minute keeps the old session; N steps a
// settable amount; log lines carry sim and wall-clock time; one notice past the scenario's duration.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "session/loop.h"
#include "session/output_dir.h"
#include "session/requests.h"
#include "session/session.h"
#include "session/status.h"
#include "session/view_transform.h"
#include "tests/test_support.h"
#include "ui/ui_state.h"

namespace snakesim {
namespace {

namespace fs = std::filesystem;

TEST(SessionUx, TheDefaultOutputFolderFollowsXdgDataHomeThenHome) {
  const char* xdg0 = std::getenv("XDG_DATA_HOME");
  const char* home0 = std::getenv("HOME");
  const std::string xdg_keep = xdg0 ? xdg0 : "", home_keep = home0 ? home0 : "";
  setenv("XDG_DATA_HOME", "/tmp/xdg-data", 1);
  EXPECT_EQ(DefaultOutputDir(), "/tmp/xdg-data/snakesim");
  setenv("XDG_DATA_HOME", "relative/dir", 1);  // not absolute: ignored, as the XDG specification says
  setenv("HOME", "/home/someone", 1);
  EXPECT_EQ(DefaultOutputDir(), "/home/someone/.local/share/snakesim");
  unsetenv("XDG_DATA_HOME");
  EXPECT_EQ(DefaultOutputDir(), "/home/someone/.local/share/snakesim");
  unsetenv("HOME");
  EXPECT_EQ(DefaultOutputDir(), "");
  if (xdg0) setenv("XDG_DATA_HOME", xdg_keep.c_str(), 1);
  if (home0) setenv("HOME", home_keep.c_str(), 1);
}

TEST(SessionUx, TimestampedNamesNeverOverwrite) {
  const std::string dir = test::TempDir("ux_unique");
  fs::create_directories(dir);
  const std::time_t now = 1797500000;
  const std::string a = UniqueOutputPath(dir, "snakesim", ".png", now);
  EXPECT_TRUE(fs::path(a).is_absolute());
  EXPECT_EQ(fs::path(a).filename().string(), "snakesim-" + TimeStamp(now) + ".png");
  std::ofstream(a) << "x";
  const std::string b = UniqueOutputPath(dir, "snakesim", ".png", now);
  EXPECT_EQ(fs::path(b).filename().string(), "snakesim-" + TimeStamp(now) + "-2.png");
  std::ofstream(b) << "x";
  EXPECT_EQ(fs::path(UniqueOutputPath(dir, "snakesim", ".png", now)).filename().string(),
            "snakesim-" + TimeStamp(now) + "-3.png");
  // A relative folder comes back absolute.
  EXPECT_TRUE(fs::path(UniqueOutputPath("rel", "session", "", now)).is_absolute());
}

TEST(SessionUx, TwoExportsInOneSecondWriteTwoFoldersAndSayWhereAbsolutely) {
  const std::string dir = test::TempDir("ux_export");
  Session s(test::Default());
  ui::UiState ui;
  RequestQueue q;
  AdvanceFrame(ui, s, q, 0.05);
  q.post(ExportSession{dir, true});
  q.post(ExportSession{dir, true});
  AdvanceFrame(ui, s, q, 0.05);
  int folders = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_TRUE(fs::exists(e.path() / "trace.csv")) << e.path();
    EXPECT_TRUE(fs::exists(e.path() / "metrics.json")) << e.path();
    ++folders;
  }
  EXPECT_EQ(folders, 2);
  ASSERT_GE(ui.messages.size(), 2u);
  for (std::size_t k = ui.messages.size() - 2; k < ui.messages.size(); ++k) {
    const std::string& m = ui.messages[k].text;
    EXPECT_EQ(m.rfind("exported " + fs::absolute(dir).lexically_normal().string() + "/session-", 0), 0u) << m;
    EXPECT_FALSE(ui.messages[k].error);
  }
}

TEST(SessionUx, AFailedExportIsAnError) {
  const std::string dir = test::TempDir("ux_export_fail");
  fs::create_directories(dir);
  std::ofstream(dir + "/file") << "not a folder";
  Session s(test::Default());
  ui::UiState ui;
  RequestQueue q;
  q.post(ExportSession{dir + "/file", true});
  AdvanceFrame(ui, s, q, 0.05);
  ASSERT_FALSE(ui.messages.empty());
  EXPECT_TRUE(ui.messages.back().error) << ui.messages.back().text;
  EXPECT_EQ(ui.messages.back().text.rfind("export failed", 0), 0u) << ui.messages.back().text;
  const std::vector<Banner> b = StatusBanners(ui, s);
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(b.back().kind, BannerKind::kError);
}

TEST(SessionUx, AResetAfterAMinuteKeepsTheOldSession) {
  const std::string dir = test::TempDir("ux_keep");
  fs::create_directories(dir);
  Scenario sc = test::Default();
  sc.duration = 1000.;
  Session s(sc);
  ui::UiState ui;
  ui.keep_dir = dir;
  ui.keep_after_s = 0.5;  // a minute, shortened
  RequestQueue q;
  q.post(ResetRun{});  // at t = 0: nothing to keep
  AdvanceFrame(ui, s, q, 0.1);
  EXPECT_TRUE(fs::is_empty(dir));
  while (s.sim().time() < 0.6) AdvanceFrame(ui, s, q, 0.1, 1e9);
  const long rows = s.rows();
  q.post(ResetRun{});
  AdvanceFrame(ui, s, q, 0.);
  EXPECT_LT(s.sim().time(), 0.01);
  int kept = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().rfind("before-reset-", 0), 0u) << e.path();
    const std::string csv = test::Slurp((e.path() / "trace.csv").string());
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), rows + 1);  // header + every step of the old run
    ++kept;
  }
  EXPECT_EQ(kept, 1);
}

TEST(SessionUx, StepOnceStepsTheAskedTimeInWholeControlSteps) {
  Session s(test::Default());
  const double dt = s.control_dt();
  RequestQueue q;
  q.post(StepOnce{});
  ApplyRequests(s, q);
  EXPECT_EQ(s.sim().steps(), 1);
  q.post(StepOnce{0.1});
  ApplyRequests(s, q);
  EXPECT_NEAR(s.sim().time(), dt + 0.1, 1e-9);
  q.post(StepOnce{1e-9});  // less than a step: still one
  ApplyRequests(s, q);
  EXPECT_NEAR(s.sim().time(), 2. * dt + 0.1, 1e-9);
}

TEST(SessionUx, LogLinesCarrySimAndWallClockTime) {
  Session s(test::Default());
  ui::UiState ui;
  RequestQueue q;
  while (s.sim().time() < 0.5) AdvanceFrame(ui, s, q, 0.1, 1e9);
  q.post(ToggleJoint{2});
  AdvanceFrame(ui, s, q, 0.);
  ASSERT_FALSE(ui.messages.empty());
  const FrontEnd::Message& m = ui.messages.back();
  EXPECT_NEAR(m.sim_time, s.sim().time(), 1e-9);
  EXPECT_EQ(m.clock.size(), 8u) << m.clock;  // 21:40:12
  const std::string line = FrontEnd::Stamped(m);
  EXPECT_NE(line.find(m.clock), std::string::npos) << line;
  EXPECT_GE(m.sim_time, 0.5);
  EXPECT_NE(line.find(fmt::format("t = {:.3f} s]", m.sim_time)), std::string::npos) << line;
  EXPECT_NE(line.find("joint 3 failed"), std::string::npos) << line;
}

TEST(SessionUx, RunningPastTheDurationGivesOneNotice) {
  Scenario sc = test::Default();
  sc.duration = 0.3;
  Session s(sc);
  ui::UiState ui;
  RequestQueue q;
  auto notices = [&] {
    return std::count_if(ui.messages.begin(), ui.messages.end(), [](const FrontEnd::Message& m) {
      return m.text.find("passed the scenario's duration") != std::string::npos;
    });
  };
  while (s.sim().time() < 0.25) AdvanceFrame(ui, s, q, 0.05, 1e9);
  EXPECT_EQ(notices(), 0);
  while (s.sim().time() < 1.) AdvanceFrame(ui, s, q, 0.05, 1e9);
  EXPECT_EQ(notices(), 1);
  q.post(ResetRun{});  // a reset re-arms it
  AdvanceFrame(ui, s, q, 0.);
  while (s.sim().time() < 0.5) AdvanceFrame(ui, s, q, 0.05, 1e9);
  EXPECT_EQ(notices(), 2);
}

TEST(SessionUx, AResetSaysThatLiveGainsAreKept) {
  Session s(test::Default());
  ui::UiState ui;
  RequestQueue q;
  q.post(ResetRun{});
  AdvanceFrame(ui, s, q, 0.);
  EXPECT_EQ(ui.messages.back().text, "reset to t = 0");
  ControllerGains g = s.gains();
  g.K_w1(0) *= 2.;
  q.post(SetGains{g});
  q.post(ResetRun{});
  AdvanceFrame(ui, s, q, 0.);
  EXPECT_NE(ui.messages.back().text.find("gains changed live are kept"), std::string::npos)
      << ui.messages.back().text;
  EXPECT_EQ(s.gains().K_w1(0), g.K_w1(0));
}

TEST(SessionUx, ATargetOffScreenIsMarkedOnTheEdge) {
  const Eigen::Vector2d lo(0, 0), hi(800, 500);
  EXPECT_FALSE(EdgeMarker({400, 250}, lo, hi, 10.));
  const auto right = EdgeMarker({2000, 250}, lo, hi, 10.);
  ASSERT_TRUE(right);
  EXPECT_NEAR(right->x(), 790., 1e-9);
  EXPECT_NEAR(right->y(), 250., 1e-9);
  const auto corner = EdgeMarker({-7400, -4550}, lo, hi, 10.);  // along the diagonal: the corner
  ASSERT_TRUE(corner);
  EXPECT_NEAR(corner->x(), 10., 1e-9);
  EXPECT_NEAR(corner->y(), 10., 1e-9);
  const auto below = EdgeMarker({400, 900}, lo, hi, 10.);
  ASSERT_TRUE(below);
  EXPECT_NEAR(below->y(), 490., 1e-9);
  EXPECT_NEAR(below->x(), 400., 1e-9);
}

// max |φ_i| and max |φ̇_i| over the joints 10 s after the operator's stop (X), having steered at 0.1 m/s,
// turning gently, for 10 s; with the serpenoid fading with the commanded speed or not.
struct AfterStop {
  double max_phi = 0., max_phid = 0., fade = 1.;
};
AfterStop StopAndWait(bool fade) {
  Session s(test::Default());
  s.set_serpenoid_fade(fade);
  s.use_operator({0.1, 0.05});
  s.advance(10., 1e9);
  EXPECT_GT(s.serpenoid_fade(), 0.999);  // moving: the full serpenoid
  s.set_operator_command({0., 0.});      // X
  s.advance(10., 1e9);
  EXPECT_FALSE(s.sim().diverged());
  const State& x = s.sim().true_state();
  const int joints = s.scenario().robot.n - 1;
  AfterStop r;
  r.max_phi = x.q.segment(3, joints).cwiseAbs().maxCoeff();
  r.max_phid = x.qd.segment(3, joints).cwiseAbs().maxCoeff();
  r.fade = s.serpenoid_fade();
  return r;
}

TEST(SessionUx, AStoppedOperatorReferenceBringsTheRobotToRest) {
  const AfterStop off = StopAndWait(false), on = StopAndWait(true);
  std::cout << "10 s after X: max |phi| " << off.max_phi << " rad, max |phi'| " << off.max_phid
            << " rad/s without the fade; " << on.max_phi << " rad, " << on.max_phid << " rad/s with it\n";
  EXPECT_LT(on.fade, 1e-3);
  EXPECT_LT(on.max_phid, 0.05);  // at rest
  EXPECT_LT(on.max_phid, 0.2 * off.max_phid);
  EXPECT_LT(on.max_phi, off.max_phi);
  // Steering again brings the serpenoid back.
  Session s(test::Default());
  s.use_operator({0., 0.});
  s.advance(3., 1e9);
  EXPECT_LT(s.serpenoid_fade(), 0.1);
  const double alpha = s.gains().serpenoid.alpha;  // what the user set, not the faded value
  EXPECT_EQ(alpha, s.built_gains().serpenoid.alpha);
  s.set_operator_command({0.1, 0.});
  s.advance(5., 1e9);
  EXPECT_GT(s.serpenoid_fade(), 0.99);
}

TEST(SessionUx, ScriptedReferencesKeepTheFullSerpenoid) {
  const Scenario paper = LoadScenario(ResolveScenarioPath("case1_right_turn"));
  Session a(paper), b(paper);
  ASSERT_EQ(a.reference_mode(), ReferenceMode::kScripted);
  b.set_serpenoid_fade(false);
  a.advance(2., 1e9);
  b.advance(2., 1e9);
  EXPECT_EQ(a.serpenoid_fade(), 1.);
  EXPECT_EQ(a.sim().true_state().q, b.sim().true_state().q);  // bit for bit
}

}  // namespace
}  // namespace snakesim
