// Replay (session/timeline.h LoadRecord, `snakesim replay`, `render --trace`): a run exported as trace.csv
// and drawn from the trace's rows at time T looks like the live run drawn at T.
//   Viewport alone: at most 0.5 % of the pixels differ by more than 24/255 (the screenshot tests'
//   tolerance); with every panel: 10 % (the toolbar says "of 19.990 s (replay)", the slider sits elsewhere,
//   the Steering section says "replay: the recorded reference" on one line where the live run has two lines
//   of key hints, which moves the Joints table below it by a line: 7.9 % measured). The measured fractions
//   are printed. The session records a row every 10 ms (SessionOptions::record_period), so the export of
//   20 s holds 2000 rows.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "session/timeline.h"
#include "tests/screenshot_check.h"
#include "tests/test_support.h"
#include "ui/headless/render.h"

namespace snakesim::ui {
namespace {

double ReplayDiff(const std::string& panels, double max_fraction) {
  const Scenario sc = test::Default();
  const std::string dir = test::TempDir("ui_replay_" + panels);
  Session live(sc);
  while (live.sim().time() < 20. - 1e-9) EXPECT_TRUE(live.step());
  EXPECT_EQ(live.export_to(dir), "");
  RenderOptions o;
  o.width = 640, o.height = 400;
  EXPECT_EQ(ParsePanels(panels, &o), "");
  o.at = 8.;

  Session replay(sc);
  LoadRecord(replay, LoadTrace(dir + "/trace.csv"));
  EXPECT_EQ(replay.rows(), 2000);  // 20 s at record_period 10 ms
  UiState rui;
  rui.timeline.replay = true;
  rui.timeline.row = RecordRowAtTime(replay, 8.);
  std::string err;
  RenderOptions ro = o;
  ro.at = 0.;
  const Image b = RenderSession(replay, rui, ro, &err);
  EXPECT_FALSE(b.empty()) << err;
  EXPECT_NEAR(ShownTime(rui.timeline, replay), 8., 1e-9);

  Session again(sc);  // the live run at 8 s
  UiState lui;
  const Image a = RenderSession(again, lui, o, &err);
  EXPECT_FALSE(a.empty()) << err;
  const ImageDiff d = CompareImages(a, b, testing::kThreshold);
  std::cout << "replay vs live, panels " << panels << ": " << 100. * d.fraction << " % of pixels differ (max "
            << d.max_delta << ")\n";
  EXPECT_TRUE(d.same_size);
  EXPECT_LE(d.fraction, max_fraction);
  if (d.fraction > max_fraction) {
    SavePng(dir + "/live.png", a);
    SavePng(dir + "/replay.png", b);
    SavePng(dir + "/diff.png", d.diff);
  }
  return d.fraction;
}

TEST(UiReplay, TheViewportOfATraceAtTLooksLikeTheLiveRunAtT) { ReplayDiff("none", 0.005); }

TEST(UiReplay, WithEveryPanelTheReplayStaysClose) { ReplayDiff("all", 0.10); }

}  // namespace
}  // namespace snakesim::ui
