// `snakesim reproduce [--out DIR] [--jobs N] [--quick]`: runs every paper scenario on both plants (Section
// VI's servo scenario on Box2D only), Case 1 with Table I's literal J, a seed spread (case1_right_turn,
// case2_sine) and the Fig. 11 sweep of v_x in one parallel batch, draws the figures headless with the app's
// plot widget and writes DIR/report.md (io/reproduce_report.h), DIR/summary.md (the README's table),
// DIR/table.csv, DIR/sweep.csv, DIR/runs/… (trace.csv, metrics.json) and DIR/fig/*.png.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "app/commands.h"
#include "batch/paper_table.h"
#include "batch/parallel.h"
#include "batch/reproduce_report.h"
#include "batch/sweep.h"
#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "io/scenario_edit.h"
#include "io/scenario_file.h"
#include "ui/headless/renderer.h"
#include "ui/report_figures.h"
#include "ui/screenshot.h"
#include "ui/trace_figure.h"

namespace snakesim::app {

namespace {

namespace fs = std::filesystem;

struct ReproduceArgs {
  std::string out = "out/reproduce";
  int jobs = 0;
  bool quick = false;
  std::string command;
};

// Quick mode (tests): every run shortened to this, the sweep to three values.
constexpr double kQuickDuration = 4.;
// Traces are written at about this period (the report's figures need no more).
constexpr double kTracePeriod = 0.01;

struct Job {
  Scenario scenario;
  RunOptions options;
  std::string rel_dir;  // relative to the output directory
};

Scenario Checked(Scenario s, const std::string& what) {
  const std::string err = ValidateScenario(s);
  if (!err.empty()) throw InputError(s.source + " (" + what + "): " + err);
  return s;
}

Job MakeJob(Scenario s, const std::string& out, const std::string& rel, bool trace, bool quick) {
  if (quick) s.duration = std::min(s.duration, kQuickDuration);
  Job j;
  j.rel_dir = rel;
  j.options.out_dir = (fs::path(out) / rel).string();
  j.options.write_trace = trace;
  j.options.trace_every = std::max(1, static_cast<int>(std::lround(kTracePeriod / s.control_dt())));
  j.scenario = std::move(s);
  return j;
}

// Draws one figure into DIR/fig/<file> and records it under key.
template <typename Fn>
void DrawFigure(ui::HeadlessRenderer& r, ReproduceData& d, const std::string& out, const std::string& key,
                const std::string& file, Fn&& fn) {
  const int w = r.width(), h = r.height();
  for (int k = 0; k < 2; ++k)  // the first frame builds the font atlas
    r.draw(
        [&](ImDrawList* dl) { fn(dl, ImVec2(0, 0), ImVec2(static_cast<float>(w), static_cast<float>(h))); });
  const std::string rel = "fig/" + file;
  if (const std::string e = ui::WritePng((fs::path(out) / rel).string(), r.pixels(), w, h); !e.empty())
    throw InputError(e);
  d.figures[key] = rel;
}

void DrawFigures(ReproduceData& d, const std::string& out, const std::vector<Job>& jobs) {
  ui::HeadlessRenderer r(1400, 1000);
  if (!r.ok()) {
    d.figure_error = r.error();
    return;
  }
  fs::create_directories(fs::path(out) / "fig");
  auto trace_of = [&](const std::string& name) -> std::string {
    for (PlantType p : {PlantType::kBox2d, PlantType::kModel})
      for (const ReproRun& run : d.cases)
        if (run.scenario.name == name && run.scenario.plant.type == p)
          return (fs::path(out) / run.dir / "trace.csv").string();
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
    DrawFigure(r, d, out, "case:" + name, name + ".png", [&](ImDrawList* dl, ImVec2 a, ImVec2 b) {
      ui::DrawTraceFigure(dl, a, b, t, name + " (" + path.substr(out.size() + 1) + ")");
    });
  }
  if (const std::string p = trace_of("case1_right_turn"); !p.empty()) {
    const TraceData t = LoadTrace(p);
    SerpenoidParams sp;
    for (const Job& j : jobs)
      if (j.scenario.name == "case1_right_turn") sp = j.scenario.serpenoid();
    DrawFigure(r, d, out, "fig3", "fig3_serpenoid_difference.png", [&](ImDrawList* dl, ImVec2 a, ImVec2 b) {
      const std::vector<double> m = ui::DrawSerpenoidDifference(
          dl, a, b, t, sp, {1, 5}, "Fig. 3: joint angle minus serpenoid reference, case1_right_turn (Box2D)");
      d.stats.fig3_max_diff_joint1 = m[0], d.stats.fig3_max_diff_joint5 = m[1];
    });
  }
  if (!d.sweep.empty()) {
    std::vector<double> vx, ep, eo;
    for (const SweepRow& row : d.sweep)
      vx.push_back(row.value), ep.push_back(row.metrics.get("e_p")), eo.push_back(row.metrics.get("e_o"));
    const std::vector<bool> outlier = SweepOutliers(d.sweep);
    DrawFigure(r, d, out, "fig11", "fig11_vx_sweep.png", [&](ImDrawList* dl, ImVec2 a, ImVec2 b) {
      ui::DrawSweepFigure(dl, a, b, vx, ep, eo, outlier,
                          "Fig. 11: tracking performance against v_x, " + d.sweep_scenario + " (Box2D)");
    });
  }
  if (const std::string p = trace_of("section6_physics_engine"); !p.empty()) {
    const TraceData t = LoadTrace(p);
    DrawFigure(r, d, out, "fig14", "fig14_torques.png", [&](ImDrawList* dl, ImVec2 a, ImVec2 b) {
      const std::vector<ui::TorqueComparison> c = ui::DrawTorqueComparison(
          dl, a, b, t, {4, 7}, 60., "Fig. 14: torque of eq. 7 and applied torque, section6_physics_engine");
      d.stats.fig14_mean_diff_joint4 = c[0].mean_abs_diff, d.stats.fig14_max_cmd_joint4 = c[0].max_abs_cmd;
      d.stats.fig14_mean_diff_joint7 = c[1].mean_abs_diff, d.stats.fig14_max_cmd_joint7 = c[1].max_abs_cmd;
    });
  }
}

int DoReproduce(const ReproduceArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string out = a.out;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError(out + ": cannot create output directory (" + ec.message() + ")");

  // 1. Every paper scenario on both plants (servo actuation exists only in Box2D).
  std::vector<Job> cases, literal, seeds, shapes, sweep;
  for (const std::string& name : ListScenarios()) {
    if (name.rfind("paper/", 0) != 0) continue;
    const std::string path = ResolveScenarioPath(name);
    const Scenario base = ParseScenario(LoadScenarioJson(path), path);
    for (PlantType p : {PlantType::kBox2d, PlantType::kModel}) {
      if (p == PlantType::kModel && base.plant.actuation == Actuation::kServo) continue;
      Scenario s = base;
      s.plant.type = p;
      cases.push_back(
          MakeJob(Checked(s, ToString(p)), out, "runs/" + base.name + "." + ToString(p), true, a.quick));
    }
  }
  // 2. Case 1 with Table I's J = 0.22 kg m², and 3. the seed spread of case1_right_turn (Box2D).
  for (const std::string name : {"case1_right_turn", "case1_sine"}) {
    const std::string path = ResolveScenarioPath("paper/" + name);
    Scenario s = ParseScenario(LoadScenarioJson(path), path);
    s.robot.J = RobotParams::TableILiteral().J;
    s.name = name + "_J0.22";
    literal.push_back(MakeJob(Checked(s, "J = 0.22"), out, "runs/J0.22/" + name, true, a.quick));
  }
  for (const std::string name : {"case1_right_turn", "case2_sine"}) {
    const std::string path = ResolveScenarioPath("paper/" + name);
    const Scenario base = ParseScenario(LoadScenarioJson(path), path);
    for (unsigned seed = 2; seed <= (a.quick ? 3u : 5u); ++seed) {
      Scenario s = base;
      s.seed = seed;
      s.name = fmt::format("{}_seed{}", name, seed);
      seeds.push_back(
          MakeJob(Checked(s, "seed"), out, fmt::format("runs/seed/{}.{}", name, seed), false, a.quick));
    }
  }
  // 4. Case 2 from the other initial shapes (the paper does not give its initial joint angles).
  for (const std::string name : {"case2_right_turn", "case2_sine"}) {
    const std::string path = ResolveScenarioPath("paper/" + name);
    const Scenario base = ParseScenario(LoadScenarioJson(path), path);
    for (const auto& [shape, label] : {std::pair{InitialShape::kSerpenoidPlain, "serpenoid_plain"},
                                       std::pair{InitialShape::kStraight, "straight"}}) {
      Scenario s = base;
      s.initial.shape = shape;
      s.name = fmt::format("{}_shape_{}", name, label);
      shapes.push_back(
          MakeJob(Checked(s, label), out, fmt::format("runs/shape/{}.{}", name, label), false, a.quick));
    }
  }
  // 5. Fig. 11: case1_sine with v_x swept over [0.01, 0.15] (paper Sec. V-E), Box2D plant.
  const std::string sweep_name = "case1_sine";
  const std::string sweep_path = ResolveScenarioPath("paper/" + sweep_name);
  const nlohmann::json sweep_doc = LoadScenarioJson(sweep_path);
  const std::vector<double> values =
      a.quick ? std::vector<double>{0.01, 0.08, 0.15} : SweepValues(0.01, 0.15, 0.005);
  for (double v : values) {
    nlohmann::json doc = sweep_doc;
    SetNumberAtPath(doc, "reference.vx", v, sweep_path);
    Scenario s = ParseScenario(doc, sweep_path);
    s.name = fmt::format("{}_vx{:g}", sweep_name, v);
    sweep.push_back(MakeJob(Checked(s, fmt::format("reference.vx = {:g}", v)), out,
                            fmt::format("runs/fig11/vx_{:.3f}", v), false, a.quick));
  }

  std::vector<Job> all;
  for (auto* group : {&cases, &literal, &seeds, &shapes, &sweep})
    all.insert(all.end(), group->begin(), group->end());
  std::vector<Scenario> scenarios;
  std::vector<RunOptions> options;
  for (const Job& j : all) scenarios.push_back(j.scenario), options.push_back(j.options);
  std::cerr << fmt::format("snakesim reproduce: {} runs into {}\n", all.size(), out);
  const std::vector<RunResult> results =
      RunScenariosInParallel(scenarios, a.jobs, options, [](int done, int total) {
        std::cerr << fmt::format("\r  {}/{} runs done", done, total) << std::flush;
      });
  std::cerr << "\n";

  ReproduceData d;
  d.command = a.command;
  d.quick = a.quick;
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  d.jobs = std::min<int>(static_cast<int>(all.size()), a.jobs > 0 ? a.jobs : static_cast<int>(hw));
  d.sweep_scenario = sweep_name;
  size_t k = 0;
  auto take = [&](const std::vector<Job>& group, std::vector<ReproRun>* into, const std::string& variant_of) {
    for (const Job& j : group) {
      const RunResult& r = results[k++];
      if (into) {
        std::string base = variant_of;
        if (base == "*") base = j.scenario.name.substr(0, j.scenario.name.find("_J0.22"));
        if (base == "seed") base = j.scenario.name.substr(0, j.scenario.name.rfind("_seed"));
        std::string label;
        if (base == "shape") {
          const size_t at = j.scenario.name.rfind("_shape_");
          base = j.scenario.name.substr(0, at), label = j.scenario.name.substr(at + 7);
        }
        into->push_back(ReproRun{j.scenario, base, label, r.metrics, r.wall_seconds, j.rel_dir});
      } else {
        d.sweep.push_back(SweepRow{values[d.sweep.size()], r.metrics, r.wall_seconds});
      }
    }
  };
  take(cases, &d.cases, "");
  take(literal, &d.literal_j, "*");
  take(seeds, &d.seed_runs, "seed");
  take(shapes, &d.shape_runs, "shape");
  take(sweep, nullptr, "");

  DrawFigures(d, out, all);
  d.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<TableRow> rows;
  for (const ReproRun& r : d.cases) rows.push_back(TableRow{r.scenario, r.metrics, r.wall_seconds});
  for (const ReproRun& r : d.literal_j) rows.push_back(TableRow{r.scenario, r.metrics, r.wall_seconds});
  WriteFileAtomically((fs::path(out) / "table.csv").string(), TableCsv(rows));
  WriteFileAtomically((fs::path(out) / "sweep.csv").string(), SweepCsv("reference.vx", d.sweep));
  WriteFileAtomically((fs::path(out) / "summary.md").string(), ReproduceSummaryMarkdown(d));
  WriteFileAtomically((fs::path(out) / "report.md").string(), ReproduceReportMarkdown(d));
  std::cout << ReproduceSummaryMarkdown(d)
            << fmt::format("wrote {}/report.md ({} runs, {} figures, {:.0f} s)\n", out, all.size(),
                           d.figures.size(), d.wall_seconds);
  if (!d.figure_error.empty()) {
    std::cerr << "snakesim: reproduce: figures not drawn: " << d.figure_error << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

Action AddReproduceCommand(CLI::App& app) {
  auto a = std::make_shared<ReproduceArgs>();
  CLI::App* c = app.add_subcommand(
      "reproduce",
      "Run every paper scenario (both plants), the Fig. 11 sweep, Section VI and Case 1 with J = 0.22; write "
      "DIR/report.md with the paper's numbers beside these and the figures as PNG");
  c->add_option("--out", a->out, "Output directory")->capture_default_str();
  c->add_option("--jobs", a->jobs, "Parallel runs (default: all cores)")->check(CLI::Range(1, 1024));
  c->add_flag("--quick", a->quick, "Shortened runs and a 3-value sweep (a smoke test, not the report)");
  return [c, a]() -> int {
    if (!c->parsed()) return -1;
    a->command = "snakesim reproduce --out " + a->out +
                 (a->jobs > 0 ? fmt::format(" --jobs {}", a->jobs) : "") + (a->quick ? " --quick" : "");
    return DoReproduce(*a);
  };
}

}  // namespace snakesim::app
