// The frame loop of every front end (session/loop.h, session/status.h): the run pauses on divergence with a
// message, a machine that cannot keep up runs slower and says so, fixed steps follow wall time × speed.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "session/loop.h"
#include "session/requests.h"
#include "session/session.h"
#include "session/status.h"
#include "tests/test_support.h"
#include "ui/ui_state.h"

namespace snakesim {
namespace {

using test::Default;
using test::RecordingController;
using ui::UiState;

TEST(SessionLoop, DivergencePausesWithAMessage) {
  Session s(Default());
  auto c = std::make_unique<RecordingController>();
  c->nan = true;
  s.sim().set_controller(std::move(c));
  UiState ui;
  RequestQueue q;
  AdvanceFrame(ui, s, q, 0.05);
  EXPECT_TRUE(s.sim().diverged());
  EXPECT_FALSE(ui.run.playing);
  ASSERT_FALSE(ui.messages.empty());
  EXPECT_NE(ui.messages.back().text.find("diverged"), std::string::npos);
  const std::vector<Banner> b = StatusBanners(ui, s);
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(b[0].kind, BannerKind::kError);
  EXPECT_NE(b[0].text.find("R resets"), std::string::npos) << b[0].text;
  // Stays paused: playing again does not step a diverged run.
  ui.run.playing = true;
  const double t = s.sim().time();
  AdvanceFrame(ui, s, q, 0.05);
  EXPECT_EQ(s.sim().time(), t);
  EXPECT_FALSE(ui.run.playing);
  q.post(ResetRun{});
  AdvanceFrame(ui, s, q, 0.05);
  EXPECT_FALSE(s.sim().diverged());
  EXPECT_EQ(s.sim().time(), 0.);
  EXPECT_FALSE(ui.run.diverged_noted);
  for (const Banner& x : StatusBanners(ui, s)) EXPECT_NE(x.kind, BannerKind::kError) << x.text;
  // Played again, the reset run (the scenario's own controller) steps.
  ui.run.playing = true;
  AdvanceFrame(ui, s, q, 0.05);
  EXPECT_GT(s.sim().time(), 0.);
}

TEST(SessionLoop, AMachineThatCannotKeepUpRunsSlowerAndSaysSo) {
  Session s(Default());
  UiState ui;
  RequestQueue q;
  ui.run.speed = 20.;
  const double frame = 1. / 30.;
  for (int k = 0; k < 30; ++k) AdvanceFrame(ui, s, q, frame, 1e-5);  // 10 µs of stepping a frame
  const double asked = 30 * frame * ui.run.speed;
  EXPECT_GT(s.sim().time(), 0.);
  EXPECT_LT(s.sim().time(), 0.5 * asked);
  EXPECT_LT(ui.run.rtf, ui.run.speed);
  EXPECT_TRUE(Lagging(ui));
  bool said = false;
  for (const Banner& b : StatusBanners(ui, s))
    said |= b.kind == BannerKind::kLagging && b.text.find("cannot keep up") != std::string::npos;
  EXPECT_TRUE(said);
  // With the time it needs, it catches up and the banner goes.
  ui.run.speed = 1.;
  for (int k = 0; k < 60; ++k) AdvanceFrame(ui, s, q, frame, std::numeric_limits<double>::infinity());
  EXPECT_FALSE(Lagging(ui));
  for (const Banner& b : StatusBanners(ui, s)) EXPECT_NE(b.kind, BannerKind::kLagging) << b.text;
}

TEST(SessionLoop, FixedStepsFollowWallTimeTimesSpeed) {
  Session s(Default());
  UiState ui;
  RequestQueue q;
  ui.run.speed = 0.5;
  for (int k = 0; k < 10; ++k) AdvanceFrame(ui, s, q, 0.02);
  EXPECT_NEAR(s.sim().time(), 10 * 0.02 * 0.5, 1.5 * s.scenario().control_dt());
  ui.run.playing = false;
  AdvanceFrame(ui, s, q, 0.02);
  const double t = s.sim().time();
  q.post(StepOnce{});
  AdvanceFrame(ui, s, q, 0.02);
  EXPECT_NEAR(s.sim().time() - t, s.scenario().control_dt(), 1e-12);
  // A budget too small for the request: the run goes slower and says so.
  const AdvanceResult r = s.advance(10., 1e-4);
  EXPECT_TRUE(r.limited);
  EXPECT_LT(r.sim_seconds, 10.);
}

}  // namespace
}  // namespace snakesim
