// What `snakesim reproduce` and `snakesim merge` of reproduce shards write after the runs
// (app/reproduce_output.h): the figures, drawn with cairo, and the report files.
#include "app/reproduce_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <thread>

#include "batch/paper_table.h"
#include "batch/reproduce_report.h"
#include "batch/sweep.h"
#include "figure/cairo_figure.h"
#include "figure/trace_figures.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/trace_csv.h"

namespace snakesim::app {

namespace {

namespace fs = std::filesystem;

// Writes one figure to DIR/fig/<stem>.<format> with cairo and records it under key.
void WriteReportFigure(ReproduceData& d, const std::string& out, const std::string& key,
                       const std::string& stem, figure::FigureFormat format, const figure::Figure& f) {
  const std::string rel = "fig/" + stem + "." + figure::ToString(format);
  figure::WriteFigure(f, (fs::path(out) / rel).string(), figure::FigureSize{1400, 1000, 1.});
  d.figures[key] = rel;
}

void DrawFigures(ReproduceData& d, const std::string& out, figure::FigureFormat format) {
  fs::create_directories(fs::path(out) / "fig");
  // The run whose trace a scenario's figure shows: Box2D's, else the model plant's.
  auto run_of = [&](const std::string& name) -> const ReproRun* {
    for (PlantType p : {PlantType::kBox2d, PlantType::kModel})
      for (const ReproRun& run : d.cases)
        if (run.scenario.name == name && run.scenario.plant.type == p) return &run;
    return nullptr;
  };
  auto trace_of = [&](const std::string& name) -> std::string {
    const ReproRun* run = run_of(name);
    if (!run) return "";
    for (const char* file :
         {"trace.csv", "trace.h5"})  // the format of --trace-format; none with --trace none
      if (const fs::path p = fs::path(out) / run->dir / file; fs::exists(p)) return p.string();
    return "";
  };
  std::vector<std::string> names;
  for (const ReproRun& run : d.cases)
    if (std::find(names.begin(), names.end(), run.scenario.name) == names.end())
      names.push_back(run.scenario.name);
  for (const std::string& name : names) {
    const std::string path = trace_of(name);
    if (path.empty()) continue;
    const TraceData t = LoadTrace(path);
    WriteReportFigure(d, out, "case:" + name, name, format,
                      figure::TraceFigure(t, name + " (" + path.substr(out.size() + 1) + ")"));
  }
  if (const std::string p = trace_of("case1_right_turn"); !p.empty()) {
    const TraceData t = LoadTrace(p);
    const SerpenoidParams sp = run_of("case1_right_turn")->scenario.serpenoid();
    std::vector<double> m;
    const figure::Figure f = figure::SerpenoidDifferenceFigure(
        t, sp, {1, 5}, "Fig. 3: joint angle minus serpenoid reference, case1_right_turn (Box2D)", &m);
    d.stats.fig3_max_diff_joint1 = m[0], d.stats.fig3_max_diff_joint5 = m[1];
    WriteReportFigure(d, out, "fig3", "fig3_serpenoid_difference", format, f);
  }
  if (!d.sweep.empty()) {
    std::vector<double> vx, ep, eo;
    for (const SweepRow& row : d.sweep)
      vx.push_back(row.value), ep.push_back(row.metrics.get("e_p")), eo.push_back(row.metrics.get("e_o"));
    WriteReportFigure(
        d, out, "fig11", "fig11_vx_sweep", format,
        figure::SweepFigure(vx, ep, eo, SweepOutliers(d.sweep),
                            "Fig. 11: tracking performance against v_x, " + d.sweep_scenario + " (Box2D)"));
  }
  if (const std::string p = trace_of("section6_physics_engine"); !p.empty()) {
    const TraceData t = LoadTrace(p);
    std::vector<figure::TorqueComparison> c;
    const figure::Figure f = figure::TorqueComparisonFigure(
        t, {4, 7}, 60., "Fig. 14: torque of eq. 7 and applied torque, section6_physics_engine", &c);
    d.stats.fig14_mean_diff_joint4 = c[0].mean_abs_diff, d.stats.fig14_max_cmd_joint4 = c[0].max_abs_cmd;
    d.stats.fig14_mean_diff_joint7 = c[1].mean_abs_diff, d.stats.fig14_max_cmd_joint7 = c[1].max_abs_cmd;
    WriteReportFigure(d, out, "fig14", "fig14_torques", format, f);
  }
}

}  // namespace

nlohmann::json ReproduceShardMeta(const ReproducePlan& plan, bool quick, int jobs, const std::string& rest,
                                  const std::string& figure_format) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  return {{"quick", quick},
          {"figure_format", figure_format},
          {"jobs", std::min<int>(static_cast<int>(plan.jobs.size()), jobs > 0 ? jobs : static_cast<int>(hw))},
          {"command_rest", rest}};
}

std::vector<std::string> ReproduceRunKeys(const ReproducePlan& plan) {
  std::vector<std::string> keys;
  for (const ReproJob& j : plan.jobs)
    keys.push_back(fmt::format("{}|{}|{}|{}|{}|{}", j.dir, j.scenario.name, j.options.write_trace,
                               static_cast<int>(j.options.trace_format), j.options.trace_every,
                               j.scenario.duration));
  return keys;
}

int WriteReproduceOutputs(ReproduceData& d, const ReproducePlan& plan, const std::string& out,
                          const ReportTemplate& report, std::chrono::steady_clock::time_point t0,
                          figure::FigureFormat figure_format) {
  DrawFigures(d, out, figure_format);
  d.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<TableRow> rows;
  for (const ReproRun& r : d.cases) rows.push_back(TableRow{r.scenario, r.metrics, r.wall_seconds});
  for (const ReproRun& r : d.literal_j) rows.push_back(TableRow{r.scenario, r.metrics, r.wall_seconds});
  WriteFileAtomically((fs::path(out) / "table.csv").string(), TableCsv(rows));
  WriteFileAtomically((fs::path(out) / "sweep.csv").string(), SweepCsv(plan.sweep_param, d.sweep));
  const std::string summary = ReproduceSummaryMarkdown(d, report);
  WriteFileAtomically((fs::path(out) / "summary.md").string(), summary);
  WriteFileAtomically((fs::path(out) / "report.md").string(), ReproduceReportMarkdown(d, report));
  std::cout << summary
            << fmt::format("wrote {}/report.md ({} runs, {} figures, {:.0f} s)\n", out, plan.jobs.size(),
                           d.figures.size(), d.wall_seconds);
  if (!d.figure_error.empty()) {
    std::cerr << "snakesim: reproduce: figures not drawn: " << d.figure_error << "\n";
    return 1;
  }
  return 0;
}

}  // namespace snakesim::app
