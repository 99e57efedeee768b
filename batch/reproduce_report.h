#pragma once
// The reproduction report of `snakesim reproduce --out DIR` (app/cmd_reproduce.cpp): every paper scenario on
// both plants, the Fig. 11 sweep of v_x, Section VI and Case 1 with Table I's literal J, written as
// DIR/report.md beside the paper's figures. This file turns the runs' results (batch/reproduce_plan.h) into
// Markdown; drawing the PNG figures is the command's job, so the text can be tested without a GL context.
//
// Its prose is in assets/report/reproduce.md (batch/reproduce_template.h): revise the text there; this
// generator computes the numbers, cells, rows and figure links and fills the template's sections.
//
// Fig. 11's outlier handling: the paper drops v_x = 0.145 from its e_o panel "because it is reasonable to
// regard it as an outlier with e_o = 7.03 × 10³". Here a sweep run is an outlier when it diverged, or when
// its e_p or e_o exceeds kOutlierFactor times the sweep's median of that metric; outliers are listed in the
// table, marked, and left out of the figure's lines.
#include <map>
#include <string>
#include <vector>

#include "batch/report_template.h"
#include "batch/reproduce_template.h"
#include "batch/sweep.h"
#include "sim/metrics.h"
#include "sim/scenario.h"

namespace snakesim {

struct ReproRun {
  Scenario scenario;       // as run (plant, J, …)
  std::string variant_of;  // variants: the name of the paper scenario this one varies
  std::string label;       // variants: what differs (e.g. the initial shape)
  Metrics metrics;
  double wall_seconds = 0.;
  std::string dir;  // where its trace.csv and metrics.json are, relative to the report
};

// Figures derived from traces for the text (the command computes them while drawing the figures).
struct ReproFigureStats {
  // Fig. 3: max_t |φ_i(t) − φ_i^r(t)| for joints 1 and 5, Case 1 right turn, Box2D plant.
  double fig3_max_diff_joint1 = 0., fig3_max_diff_joint5 = 0.;
  // Fig. 14: mean_t |τ_i^cmd − τ_i| over the first 60 s of Section VI, joints 4 and 7, and max |τ^cmd|.
  double fig14_mean_diff_joint4 = 0., fig14_mean_diff_joint7 = 0.;
  double fig14_max_cmd_joint4 = 0., fig14_max_cmd_joint7 = 0.;
};

struct ReproduceData {
  std::vector<ReproRun> cases;       // every paper scenario × plant (servo scenarios: Box2D only)
  std::vector<ReproRun> literal_j;   // Case 1 with J = 0.22 kg m² (Table I as printed), Box2D plant
  std::vector<ReproRun> seed_runs;   // paper scenarios (Box2D) with other seeds than the scenario's
  std::vector<ReproRun> shape_runs;  // paper scenarios (Box2D) from other initial shapes (label: the shape)
  std::string sweep_scenario;        // the Fig. 11 sweep: this scenario with reference.vx swept
  std::vector<SweepRow> sweep;
  std::map<std::string, std::string> figures;  // figure key ("case:<name>", "fig3", "fig11", "fig14") → path
  std::string figure_error;                    // why figures are missing, if they are
  ReproFigureStats stats;
  std::string command;  // the command line that produced it
  int jobs = 1;
  double wall_seconds = 0.;
  bool quick = false;  // shortened runs (tests): numbers not comparable with the paper
};

constexpr double kOutlierFactor = 10.;
// One flag per sweep row: diverged, or e_p or e_o above kOutlierFactor × the median of the finite values.
std::vector<bool> SweepOutliers(const std::vector<SweepRow>& rows);

// The short table the README shows (DIR/summary.md): one row per scenario, max e_x, max e_y and mean e_θ on
// both plants beside the paper's.
std::string ReproduceSummaryMarkdown(const ReproduceData& d, const ReportTemplate& t);
// DIR/report.md.
std::string ReproduceReportMarkdown(const ReproduceData& d, const ReportTemplate& t);
// The same with LoadReproduceTemplate().
std::string ReproduceSummaryMarkdown(const ReproduceData& d);
std::string ReproduceReportMarkdown(const ReproduceData& d);

}  // namespace snakesim
