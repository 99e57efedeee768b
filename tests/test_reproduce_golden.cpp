// The reproduction report's exact text (batch/reproduce_report.h) for fixed results, against files that the
// generator wrote before its prose moved into assets/report/reproduce.md: tests/reproduce_golden/*.md. The
// fixtures between them take every branch of the generator (quick mode, missing figures with and without a
// reason, estimators, divergence, cases with and without notes, seed, shape and J = 0.22 variants, a sweep
// with outliers, both inertia verdicts, no data at all), so a change of one byte in any part of the report
// fails here. SNAKESIM_UPDATE_GOLDEN=1 rewrites the files instead and skips (tests/golden.h; only for a
// deliberate change of the report's text; review the diff).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include "batch/reproduce_report.h"
#include "tests/golden.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

std::string GoldenPath(const std::string& file) {
  return std::string(SNAKESIM_SOURCE_DIR) + "/tests/reproduce_golden/" + file;
}

// Compares text with the golden file, or rewrites the file under SNAKESIM_UPDATE_GOLDEN=1.
void ExpectGolden(const std::string& text, const std::string& file) {
  const std::string path = GoldenPath(file);
  if (test::UpdatingGolden()) {
    std::ofstream(path, std::ios::binary) << text;
    GTEST_SKIP() << "rewrote " << path;
  }
  const std::string expected = test::Slurp(path);
  ASSERT_FALSE(expected.empty()) << path << " is missing";
  if (text == expected) return;
  size_t at = 0;
  while (at < text.size() && at < expected.size() && text[at] == expected[at]) ++at;
  const size_t from = at < 80 ? 0 : at - 80;
  ADD_FAILURE() << path << " differs at byte " << at << " (generated " << text.size() << " bytes, expected "
                << expected.size() << ")\n--- expected:\n"
                << expected.substr(from, 240) << "\n--- generated:\n"
                << text.substr(from, 240);
}

struct GoldenMetric {
  std::string key;
  double value;
};

ReproRun GoldenRun(const std::string& name, PlantType plant, const std::string& description,
                   const std::vector<GoldenMetric>& metrics,
                   const std::vector<std::pair<std::string, double>>& paper = {}) {
  ReproRun r;
  r.scenario.name = name;
  r.scenario.description = description;
  r.scenario.plant.type = plant;
  r.scenario.paper = paper;
  for (const GoldenMetric& m : metrics) r.metrics.set(m.key, m.value);
  r.wall_seconds = 1.25 + 0.5 * static_cast<double>(name.size() % 7);
  r.dir = "runs/" + name + "." + ToString(plant);
  return r;
}

const std::vector<std::pair<std::string, double>> kGoldenPaperCase1 = {
    {"max_err_x", 0.27}, {"max_err_y", 0.19}, {"mean_err_theta", 0.0602}, {"max_err_theta_after_10s", 0.21}};

std::vector<GoldenMetric> GoldenErrors(double ex, double ey, double eth, double extra = 0.) {
  return {{"duration", 100.},
          {"max_err_x", ex},
          {"max_err_y", ey},
          {"mean_err_theta", eth},
          {"max_err_theta", 0.4 + extra},
          {"max_err_theta_after_10s", 0.18 + extra},
          {"e_p", 0.61 + extra},
          {"e_o", 0.33},
          {"max_tau_norm", 2.5 + extra},
          {"rms_est_err_pos", 0.0123},
          {"rms_est_err_phi", 0.00456}};
}

SweepRow GoldenSweepRow(double vx, double ep, double eo, const std::string& diverged = "") {
  SweepRow r;
  r.value = vx;
  r.metrics.set("e_p", ep);
  r.metrics.set("e_o", eo);
  r.metrics.set("max_err_x", 0.1 + vx);
  r.metrics.set("max_err_y", 0.05 + 2 * vx);
  r.metrics.diverged = !diverged.empty();
  r.metrics.divergence = diverged;
  r.wall_seconds = 0.5;
  return r;
}

// Every section, every figure drawn, full runs.
ReproduceData GoldenFull() {
  ReproduceData d;
  d.command = "snakesim reproduce --out docs/reproduction";
  d.jobs = 2;
  d.wall_seconds = 248.4;
  d.sweep_scenario = "case1_sine";
  const std::string c1 =
      "Case 1 of the paper (Sec. V-A): the right turn with every joint working. The EKF estimates the state.";
  d.cases = {GoldenRun("case1_right_turn", PlantType::kBox2d, c1, GoldenErrors(0.299, 0.182, 0.0592),
                       kGoldenPaperCase1),
             GoldenRun("case1_right_turn", PlantType::kModel, c1, GoldenErrors(0.301, 0.176, 0.0597),
                       kGoldenPaperCase1),
             GoldenRun("case2_sine", PlantType::kBox2d, "Joint 5 free, sine reference; no period at the end",
                       GoldenErrors(0.9, 0.55, 0.071, 1.), {{"max_err_x", 0.41}, {"e_p", 0.}}),
             GoldenRun("case2_sine", PlantType::kModel, "Joint 5 free, sine reference; no period at the end",
                       GoldenErrors(std::nan(""), 0.5, 0.07)),
             GoldenRun("section6_physics_engine", PlantType::kBox2d, "Section VI. Servo joints.",
                       GoldenErrors(0.05, 0.04, 0.02)),
             GoldenRun("my_case", PlantType::kModel, "", GoldenErrors(1.5e3, 2e-5, 3.14159))};
  d.cases[0].scenario.estimator = EstimatorKind::kEkf;
  d.cases[1].scenario.estimator = EstimatorKind::kEkf;
  d.cases[4].scenario.estimator = EstimatorKind::kPseudoDiff;
  d.cases[3].metrics.diverged = true;
  d.cases[3].metrics.divergence = "non-finite state at t = 12.3 s";
  d.cases[4].scenario.plant.actuation = Actuation::kServo;

  ReproRun lj1 = GoldenRun("case1_right_turn_J0.22", PlantType::kBox2d, c1,
                           GoldenErrors(0.368, 0.117, 0.0499), kGoldenPaperCase1);
  lj1.scenario.robot.J = 0.22;
  lj1.variant_of = "case1_right_turn";
  lj1.dir = "runs/J0.22/case1_right_turn";
  ReproRun lj2 = GoldenRun("case1_sine_J0.22", PlantType::kBox2d, "", GoldenErrors(0.5, 0.2, 0.06));
  lj2.scenario.robot.J = 0.22;
  lj2.variant_of = "case1_sine";  // not among the cases: no rod row
  lj2.metrics.diverged = true;
  d.literal_j = {lj1, lj2};

  for (unsigned seed = 2; seed <= 3; ++seed) {
    ReproRun s = GoldenRun(fmt::format("case1_right_turn_seed{}", seed), PlantType::kBox2d, c1,
                           GoldenErrors(0.28 + 0.01 * seed, 0.17 + 0.02 * seed, 0.058), kGoldenPaperCase1);
    s.scenario.seed = seed;
    s.variant_of = "case1_right_turn";
    d.seed_runs.push_back(s);
    ReproRun t = GoldenRun(fmt::format("case2_sine_seed{}", seed), PlantType::kBox2d, "",
                           GoldenErrors(0.8, 0.5 + 0.1 * seed, 0.07), {{"max_err_x", 0.41}});
    t.scenario.seed = seed;
    t.variant_of = "case2_sine";
    d.seed_runs.push_back(t);
  }
  // A variant whose paper scenario is not among the cases.
  ReproRun lone = GoldenRun("case9_seed2", PlantType::kBox2d, "", GoldenErrors(0.1, 0.2, 0.3));
  lone.scenario.seed = 2;
  lone.variant_of = "case9";
  d.seed_runs.push_back(lone);

  for (const char* shape : {"serpenoid_plain", "straight"}) {
    ReproRun s = GoldenRun(std::string("case2_sine_shape_") + shape, PlantType::kBox2d, "",
                           GoldenErrors(0.7, 0.45, 0.069, shape[1] == 't' ? 0.5 : 0.), {{"max_err_x", 0.41}});
    s.variant_of = "case2_sine";
    s.label = shape;
    d.shape_runs.push_back(s);
  }

  d.sweep = {GoldenSweepRow(0.01, 6.7, 4.9), GoldenSweepRow(0.08, 1.5, 1.2),
             GoldenSweepRow(0.145, 1.7, 7.03e3), GoldenSweepRow(0.15, 2.5, 0.69, "spinning at t = 80 s"),
             GoldenSweepRow(0.155, std::nan(""), 0.6)};
  d.figures = {{"case:case1_right_turn", "fig/case1_right_turn.png"},
               {"case:case2_sine", "fig/case2_sine.png"},
               {"case:section6_physics_engine", "fig/section6_physics_engine.png"},
               {"case:my_case", "fig/my_case.png"},
               {"fig3", "fig/fig3_serpenoid_difference.png"},
               {"fig11", "fig/fig11_vx_sweep.png"},
               {"fig14", "fig/fig14_torques.png"}};
  d.stats.fig3_max_diff_joint1 = 0.512;
  d.stats.fig3_max_diff_joint5 = 0.0734;
  d.stats.fig14_mean_diff_joint4 = 0.0211;
  d.stats.fig14_mean_diff_joint7 = 0.0199;
  d.stats.fig14_max_cmd_joint4 = 3.3;
  d.stats.fig14_max_cmd_joint7 = 1.87;
  return d;
}

// Quick mode, some figures missing with a reason, the literal J closer than the rod.
ReproduceData GoldenQuick() {
  ReproduceData d = GoldenFull();
  d.quick = true;
  d.command = "snakesim reproduce --out /tmp/rq --jobs 2 --quick";
  d.wall_seconds = 9.6;
  d.figures.erase("fig11");
  d.figures.erase("case:case2_sine");
  d.figure_error = "OSMesa: no context";
  d.literal_j.resize(1);
  std::swap(d.cases[0].metrics, d.literal_j[0].metrics);
  d.seed_runs.clear();
  d.sweep = {GoldenSweepRow(0.01, 1., 1.), GoldenSweepRow(0.08, 1.1, 0.9), GoldenSweepRow(0.15, 0.9, 1.2)};
  return d;
}

// The figures missing without a reason (ReproduceData as built, before drawing), one case only.
ReproduceData GoldenNoFigures() {
  ReproduceData d = GoldenFull();
  d.cases.resize(1);
  d.figures.clear();
  d.shape_runs.clear();
  d.literal_j.clear();
  d.sweep.clear();
  return d;
}

TEST(ReproduceGolden, EverySectionWithEveryFigure) {
  ExpectGolden(ReproduceReportMarkdown(GoldenFull()), "full_report.md");
  ExpectGolden(ReproduceSummaryMarkdown(GoldenFull()), "full_summary.md");
}

TEST(ReproduceGolden, QuickModeWithMissingFigures) {
  ExpectGolden(ReproduceReportMarkdown(GoldenQuick()), "quick_report.md");
  ExpectGolden(ReproduceSummaryMarkdown(GoldenQuick()), "quick_summary.md");
}

TEST(ReproduceGolden, NoFiguresAndNoVariants) {
  ExpectGolden(ReproduceReportMarkdown(GoldenNoFigures()), "nofigures_report.md");
}

TEST(ReproduceGolden, NoDataAtAll) {
  ExpectGolden(ReproduceReportMarkdown(ReproduceData{}), "empty_report.md");
  ExpectGolden(ReproduceSummaryMarkdown(ReproduceData{}), "empty_summary.md");
}

}  // namespace
}  // namespace snakesim
