// The reproduction report's text from given results (batch/reproduce_report.h): the Fig. 11 outlier rule, the
// paper's figures beside the measured ones, and the verdict on Table I's J taken from the numbers.
#include <gtest/gtest.h>

#include "batch/reproduce_report.h"

namespace snakesim {
namespace {

SweepRow SweepRowOf(double vx, double ep, double eo, bool diverged = false) {
  SweepRow r;
  r.value = vx;
  r.metrics.set("e_p", ep);
  r.metrics.set("e_o", eo);
  r.metrics.diverged = diverged;
  return r;
}

TEST(ReproduceReport, SweepOutliersAreDivergedOrFarAboveTheMedian) {
  // The paper's case: one run with e_o = 7.03e3 among values near 1.
  const std::vector<SweepRow> rows = {SweepRowOf(0.13, 0.9, 0.5),  SweepRowOf(0.135, 1.0, 0.52),
                                      SweepRowOf(0.14, 1.3, 0.56), SweepRowOf(0.145, 1.7, 7.03e3),
                                      SweepRowOf(0.15, 2.5, 0.69), SweepRowOf(0.155, 1.1, 0.6, true)};
  const std::vector<bool> o = SweepOutliers(rows);
  EXPECT_EQ(o, (std::vector<bool>{false, false, false, true, false, true}));
  // Nothing stands out: nothing is dropped, even with a clear trend.
  const std::vector<SweepRow> trend = {SweepRowOf(0.01, 6.7, 4.9), SweepRowOf(0.05, 1.5, 1.2),
                                       SweepRowOf(0.1, 1.0, 0.6)};
  EXPECT_EQ(SweepOutliers(trend), (std::vector<bool>{false, false, false}));
}

ReproRun MakeRun(const std::string& name, PlantType plant, double ex, double ey, double eth,
                 double J = 2.2e-4) {
  ReproRun r;
  r.scenario.name = name;
  r.scenario.plant.type = plant;
  r.scenario.robot.J = J;
  r.scenario.paper = {{"max_err_x", 0.27}, {"max_err_y", 0.19}, {"mean_err_theta", 0.0602}};
  r.metrics.set("duration", 100.);
  r.metrics.set("max_err_x", ex);
  r.metrics.set("max_err_y", ey);
  r.metrics.set("mean_err_theta", eth);
  r.dir = "runs/" + name + "." + ToString(plant);
  return r;
}

TEST(ReproduceReport, ShowsThePaperBesideBothPlantsAndJudgesTheInertiaByTheNumbers) {
  ReproduceData d;
  d.command = "snakesim reproduce --out x";
  d.cases = {MakeRun("case1_right_turn", PlantType::kBox2d, 0.299, 0.182, 0.0592),
             MakeRun("case1_right_turn", PlantType::kModel, 0.301, 0.176, 0.0597)};
  ReproRun lj = MakeRun("case1_right_turn_J0.22", PlantType::kBox2d, 0.368, 0.117, 0.0499, 0.22);
  lj.variant_of = "case1_right_turn";
  d.literal_j = {lj};
  const std::string md = ReproduceReportMarkdown(d);
  EXPECT_NE(md.find("| case1_right_turn | truth | 0.299 / 0.301 (0.27) | 0.182 / 0.176 (0.19) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("**The rod inertia J = 2.2 × 10⁻⁴ kg m² reproduces the paper's numbers more closely.**"),
            std::string::npos);
  // Swap the numbers: the verdict follows them.
  std::swap(d.cases[0].metrics, d.literal_j[0].metrics);
  EXPECT_NE(ReproduceReportMarkdown(d).find("**The literal J = 0.22 kg m² reproduces"), std::string::npos);
  // Missing figures say why.
  d.figure_error = "no OSMesa";
  EXPECT_NE(ReproduceReportMarkdown(d).find("*(figure not drawn: no OSMesa)*"), std::string::npos);
}

}  // namespace
}  // namespace snakesim
