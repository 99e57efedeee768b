// The failure set shared by the atlas and the tuning (batch/failure_set.h), the recovery criterion
// (batch/recovery.h) and atlas.csv's mode / recovered columns (batch/atlas.h), and the report's per-mode
// sections and recovered-cells count (batch/atlas_report.h).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "batch/atlas.h"
#include "batch/atlas_report.h"
#include "batch/failure_set.h"
#include "io/input_error.h"
#include "io/scenario_file.h"
#include "sim/metrics.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

TEST(FailureSet, CasesInTheirOrderAndCheckedNames) {
  FailureSetOptions o;
  o.joints = {3, 7};
  o.times = {0., 50.};
  o.modes = {"free", "locked", "weak"};
  const FailureSet s = MakeFailureSet(o, 10, 100., "x.json");
  ASSERT_EQ(s.cases.size(), 13u);  // the issue-22 count: 1 + 2 joints x 2 times x 3 modes
  EXPECT_TRUE(s.cases[0].healthy());
  EXPECT_EQ(s.cases[1].joints, std::vector<int>{3});
  EXPECT_EQ(s.cases[2].time, 50.);
  EXPECT_EQ(s.cases[5].mode, "locked");
  EXPECT_EQ(FailureEntries(s.cases[1]), nlohmann::json::parse(R"([{"joint":3,"at":0.0}])"));
  EXPECT_EQ(FailureEntries(s.cases[5]), nlohmann::json::parse(R"([{"joint":3,"at":0.0,"mode":"locked"}])"));
  o.modes = {"lockd"};
  try {
    MakeFailureSet(o, 10, 100., "x.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'locked'"), std::string::npos) << e.what();
  }
  o.modes = {"free"};
  o.joints = {10};
  EXPECT_THROW(MakeFailureSet(o, 10, 100., "x.json"), InputError);
  o.joints = {3};
  o.times = {100.};
  EXPECT_THROW(MakeFailureSet(o, 10, 100., "x.json"), InputError);
}

TEST(Recovery, RunsAndCellsByTheCriterion) {
  Metrics m;
  m.set("mean_err_pos_after_failure", 0.3);
  EXPECT_DOUBLE_EQ(RecoveryRatio(m, 0.2), 1.5);
  EXPECT_TRUE(RunRecovers(RecoveryRatio(m, 0.2), 1.5));
  EXPECT_FALSE(RunRecovers(RecoveryRatio(m, 0.19), 1.5));
  m.diverged = true;
  EXPECT_EQ(RecoveryRatio(m, 0.2), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(CellRecovers(7, 10));
  EXPECT_FALSE(CellRecovers(2, 3));
  EXPECT_TRUE(CellRecovers(3, 3));
  EXPECT_FALSE(CellRecovers(0, 0));
}

// R1 by hand: e_p(t) = t held over each 0.1 s control step, joint 2 failed from t = 2 s: the mean after the
// failure is the rectangle rule's mean of e_p over [2, 4); a window from 1 s likewise over [1, 4).
TEST(Recovery, TheMeanAfterTheFailureAndTheWindowsAreTheRectangleRulesMeans) {
  MetricsAccumulator acc;
  acc.set_windows({1., 10.});
  double after = 0., from1 = 0.;
  State x(3);
  for (int k = 0; k < 40; ++k) {
    TraceRow row;
    row.t = 0.1 * k;
    x.q(0) = row.t;  // the reference stays at the origin: e_p = t
    row.x = x;
    row.failed = {false, row.t >= 2.};
    acc.add(row);
    if (k >= 20) after += 0.1 * row.t;
    if (k >= 10) from1 += 0.1 * row.t;
  }
  const Metrics m = acc.finish(4., x, 40, false, "");
  EXPECT_NEAR(m.get("mean_err_pos_after_failure"), after / 2., 1e-12);
  const std::vector<double> w = acc.window_means(4.);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[0], from1 / 3., 1e-12);
  EXPECT_TRUE(std::isnan(w[1]));  // not reached
  MetricsAccumulator healthy;
  TraceRow row;
  row.x = State(3);
  row.failed = {false, false};
  healthy.add(row);
  EXPECT_TRUE(std::isnan(healthy.finish(1., State(3), 1, false, "").get("mean_err_pos_after_failure")));
}

// A real atlas (Case 2 on the model plant, true state, 6 s): recovered and its ratio follow from the rows,
// atlas.csv reads back, and the report counts the recovered cells.
TEST(AtlasRecovery, RecoveredFollowsFromTheRowsAndSurvivesTheCsv) {
  nlohmann::json doc = LoadScenarioJson(ResolveScenarioPath("case2_right_turn_truth"));
  doc["duration"] = 6.;
  doc["plant"]["type"] = "model";
  AtlasOptions o;
  o.joints = {2, 5};
  o.times = {0., 3.};
  o.seeds = {1, 2};
  const AtlasPlan plan = MakeAtlasPlan(doc, "case2", o);
  ASSERT_EQ(plan.cases.size(), 10u);
  const std::vector<AtlasRow> rows = RunAtlas(plan, 2);
  int recovered = 0;
  for (const AtlasRow& r : rows) {
    if (r.c.joints.empty()) {
      ASSERT_EQ(r.healthy_windows.size(), 2u);
      EXPECT_DOUBLE_EQ(r.healthy_windows[0].second, r.metrics.get("mean_err_pos"));  // the window from 0
      continue;
    }
    const AtlasRow* base = nullptr;
    for (const AtlasRow& b : rows)
      if (b.c.joints.empty() && b.c.seed == r.c.seed) base = &b;
    ASSERT_NE(base, nullptr);
    const double healthy = base->healthy_windows[r.c.time == 0. ? 0 : 1].second;
    EXPECT_DOUBLE_EQ(r.recovery_ratio, r.metrics.get("mean_err_pos_after_failure") / healthy);
    EXPECT_EQ(r.recovered, r.recovery_ratio <= 1.5);
    if (r.c.time == 0.) {
      EXPECT_DOUBLE_EQ(r.metrics.get("mean_err_pos_after_failure"), r.metrics.get("mean_err_pos"));
    }
    recovered += r.recovered;
  }
  const std::vector<AtlasRow> back = ParseAtlasCsv(AtlasCsv(rows), "atlas.csv");
  ASSERT_EQ(back.size(), rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(back[k].recovered, rows[k].recovered);
    EXPECT_EQ(back[k].c.mode, "free");
    EXPECT_EQ(back[k].healthy_windows, rows[k].healthy_windows);
  }
  // Marked again from the rows alone (a merge of shards): the same.
  std::vector<AtlasRow> again = back;
  for (AtlasRow& r : again) r.recovered = !r.recovered;
  MarkRecovered(again, 1.5);
  for (size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(again[k].recovered, rows[k].recovered);
  AtlasReportMeta meta;
  meta.name = "case2";
  const AtlasReport rep = MakeAtlasReport(rows, meta);
  EXPECT_NE(rep.markdown.find("## Recovered cells"), std::string::npos);
  EXPECT_NE(rep.markdown.find("### Single failures, mode `free`"), std::string::npos);
  EXPECT_NE(rep.markdown.find("Most critical (free): joint"), std::string::npos);
  int cells = 0;
  for (int j : {2, 5})
    for (double t : {0., 3.}) {
      int rec = 0;
      for (const AtlasRow& r : rows)
        if (r.c.joints == std::vector<int>{j} && r.c.time == t) rec += r.recovered;
      cells += CellRecovers(rec, 2);
    }
  EXPECT_NE(rep.markdown.find(fmt::format("| cost_descent | free | {} | 4 |", cells)), std::string::npos)
      << rep.markdown;
}

// A diverged run's mean error covers only the time before it stopped: the ranking puts the joint with the
// diverged run first even though its mean error is the lowest.
TEST(AtlasReport, ADivergedJointRanksMostCriticalWhateverItsMeanError) {
  std::vector<AtlasRow> rows;
  auto row = [&](std::vector<int> joints, double mean, bool diverged) {
    AtlasRow r;
    r.c.joints = std::move(joints);
    r.c.seed = 1;
    r.c.controller = "cost_descent";
    r.c.mode = "weak";
    r.metrics.set("mean_err_pos", mean);
    r.metrics.diverged = diverged;
    rows.push_back(r);
  };
  row({}, 0.1, false);
  row({3}, 0.8, false);
  row({7}, 0.5, true);
  row({9}, 0.3, false);
  AtlasReportMeta meta;
  meta.name = "x";
  const std::string md = MakeAtlasReport(rows, meta).markdown;
  EXPECT_NE(md.find("Most critical (weak): joint 7 (0.5 m, 1 diverged); least critical: joint 9 (0.3 m)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 2 | 3 | 0.8 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace snakesim
