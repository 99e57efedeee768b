// `snakesim reproduce [--out DIR] [--jobs N] [--quick]`: runs batch/reproduce_plan.h's plan (every paper
// scenario on both plants, Section VI's servo scenario on Box2D only, Case 1 with Table I's literal J, a seed
// spread, other initial shapes and the Fig. 11 sweep of v_x) in one parallel batch, draws the figures
// with cairo (figure/cairo_figure.h, the figures the app's plot widget draws) and writes DIR/report.md and
// DIR/summary.md (batch/reproduce_report.h), DIR/table.csv, DIR/sweep.csv, DIR/runs/… (trace.csv,
// metrics.json) and DIR/fig/*.png (or .svg, .pdf: --figure-format).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "app/commands.h"
#include "app/progress.h"
#include "app/reproduce_output.h"
#include "batch/paper_table.h"
#include "batch/parallel.h"
#include "batch/reproduce_plan.h"
#include "batch/reproduce_report.h"
#include "batch/shard.h"
#include "batch/sweep.h"
#include "figure/cairo_figure.h"
#include "figure/trace_figures.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/trace_csv.h"

namespace snakesim::app {

namespace {

namespace fs = std::filesystem;

struct ReproduceArgs {
  std::string out = "out/reproduce";
  int jobs = 0;
  bool quick = false;
  std::string command, command_rest;  // the command line; its options after --out DIR
  std::string figure_format = "png";
  TraceArgs trace;
  std::string shard;
};

// --shard I/N: only the shard's runs (each writes DIR/<its dir>/ as in the whole plan), their results as
// DIR/reproduce_runs.csv and DIR/shard.json; snakesim merge draws the figures and writes the report.
int ReproduceShard(const ReproduceArgs& a, const ReproducePlan& plan, const ShardSpec& shard) {
  const std::vector<int> runs = ShardRuns(static_cast<int>(plan.jobs.size()), shard);
  std::vector<Scenario> scenarios;
  std::vector<RunOptions> options;
  for (int k : runs) scenarios.push_back(plan.jobs[k].scenario), options.push_back(plan.jobs[k].options);
  std::cerr << fmt::format("snakesim reproduce: shard {}/{}: {} of {} runs into {}\n", shard.index,
                           shard.count, runs.size(), plan.jobs.size(), a.out);
  Progress progress("reproduce");
  const std::vector<RunResult> results = RunScenariosInParallel(
      scenarios, a.jobs, options, [&progress](int done, int total) { progress.count(done, total); });
  progress.clear();
  WriteFileAtomically((fs::path(a.out) / "reproduce_runs.csv").string(), ShardResultsCsv(runs, results));
  ShardManifest m;
  m.command = "reproduce";
  m.index = shard.index, m.count = shard.count, m.total = static_cast<int>(plan.jobs.size());
  m.runs = runs;
  m.fingerprint = ShardFingerprint(ReproduceRunKeys(plan));
  m.files = {{"reproduce_runs.csv", 1}};
  m.meta = ReproduceShardMeta(plan, a.quick, a.jobs, a.command_rest, a.figure_format);
  WriteShardManifest(a.out, m);
  std::cout << fmt::format(
      "wrote {}/runs/…, reproduce_runs.csv and shard.json (shard {}/{}: {} of {} runs); "
      "combine the shards with snakesim merge\n",
      a.out, shard.index, shard.count, runs.size(), plan.jobs.size());
  return 0;
}

int DoReproduce(const ReproduceArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const ReportTemplate report = LoadReproduceTemplate();  // a broken template stops before the runs
  const std::string out = a.out;
  const OutputLock lock(out, "--out");  // before any simulation

  ReproducePlan plan = MakeReproducePlan(out, a.quick);
  const RunOptions trace = a.trace.options();
  for (ReproJob& j : plan.jobs) {
    if (!j.options.write_trace) continue;  // the plan's runs without a trace (seed spreads, the sweep)
    j.options.write_trace = trace.write_trace;
    j.options.trace_format = trace.trace_format;
    if (a.trace.every > 0) j.options.trace_every = a.trace.every;  // else the plan's (about kTracePeriod)
  }
  if (!a.shard.empty()) return ReproduceShard(a, plan, ParseShard(a.shard));
  std::cerr << fmt::format("snakesim reproduce: {} runs into {}\n", plan.jobs.size(), out);
  Progress progress("reproduce");
  ReproduceData d =
      RunReproducePlan(plan, a.jobs, [&progress](int done, int total) { progress.count(done, total); });
  progress.clear();
  d.command = a.command;
  return WriteReproduceOutputs(d, plan, out, report, t0,
                               figure::ParseFigureFormat(a.figure_format, "--figure-format"));
}

}  // namespace

Action AddReproduceCommand(CLI::App& app) {
  auto a = std::make_shared<ReproduceArgs>();
  CLI::App* c = app.add_subcommand(
      "reproduce",
      "Run every paper scenario (both plants), the Fig. 11 sweep, Section VI and Case 1 with J = 0.22; write "
      "DIR/report.md with the paper's numbers beside these and the figures (PNG, SVG or PDF)");
  c->add_option("--out", a->out, "Output directory")->capture_default_str();
  c->add_option("--jobs", a->jobs, "Parallel runs (default: all cores)")->check(CLI::Range(1, 1024));
  c->add_flag("--quick", a->quick, "Shortened runs and a 3-value sweep (a smoke test, not the report)");
  c->add_option("--figure-format", a->figure_format, "Figures as png, svg or pdf (cairo)")
      ->check(CLI::IsMember({"png", "svg", "pdf"}))
      ->capture_default_str();
  AddTraceOptions(c, a->trace);
  AddShardOption(c, a->shard);
  return [c, a]() -> int {
    if (!c->parsed()) return -1;
    a->command_rest = (a->jobs > 0 ? fmt::format(" --jobs {}", a->jobs) : "") + (a->quick ? " --quick" : "") +
                      (a->figure_format == "png" ? "" : " --figure-format " + a->figure_format) +
                      (a->trace.trace.empty() ? "" : " --trace " + a->trace.trace) +
                      (a->trace.format.empty() ? "" : " --trace-format " + a->trace.format) +
                      (a->trace.every > 0 ? fmt::format(" --trace-every {}", a->trace.every) : "");
    a->command = "snakesim reproduce --out " + a->out + a->command_rest;
    return DoReproduce(*a);
  };
}

}  // namespace snakesim::app
