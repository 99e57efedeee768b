#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/progress.h"
#include "batch/run.h"
#include "io/atomic_file.h"
#include "io/scenario_load.h"

namespace snakesim::app {

namespace {
struct RunArgs {
  std::string scenario;
  std::string plant;
  double duration = -1.;
  std::string out = "out";
  std::vector<std::string> sets;
  TraceArgs trace;
};

int DoRun(const RunArgs& a) {
  // The scenario document (a file, a registered name, or `-`: standard input), edited by --set, --plant and
  // --duration before it is parsed (io/scenario_load.h): every value gets the file's checks, and trace.h5
  // keeps the document that ran.
  ScenarioDocument d = LoadScenarioDocument(a.scenario);
  ScenarioOverrides ov;
  ov.add_sets(a.sets);
  if (!a.plant.empty()) ov.plant = a.plant;
  if (a.duration >= 0.) ov.duration = a.duration;
  Scenario s = OverrideAndParse(d, ov);
  if (a.scenario == "-" && !d.doc.contains("name")) s.name = "stdin";
  const nlohmann::json& doc = d.doc;
  RunOptions opt = a.trace.options();
  const OutputLock lock(a.out, "--out");  // before any simulation: a bad --out or a busy one fails now
  opt.out_dir = a.out;
  Progress progress("run " + s.name, 1.);
  if (progress.enabled())
    opt.on_step = [&progress, &s](const Simulation& sim) {
      if (sim.steps() % 256 == 0) progress.time(sim.time(), s.duration);
      return true;
    };
  opt.scenario_json = doc.dump(2);
  const RunResult r = RunScenario(s, opt);
  progress.clear();
  std::cout << SummaryLine(r.metrics, s, r.wall_seconds) << "\n";
  if (r.trace_path.empty())
    std::cout << "wrote " << r.metrics_path << " (no trace: --trace none)\n";
  else
    std::cout << "wrote " << r.trace_path << " and " << r.metrics_path << "\n";
  return r.metrics.diverged ? 3 : 0;
}
}  // namespace

Action AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* c = app.add_subcommand(
      "run", "Run a scenario headless; write DIR/trace.csv (or trace.h5) and DIR/metrics.json");
  c->add_option("scenario", args->scenario,
                "Scenario file, registered name (e.g. default, case1_right_turn), or - for standard input")
      ->required();
  c->add_option("--plant", args->plant, "Override the scenario's plant")
      ->check(CLI::IsMember({"box2d", "model"}));
  c->add_option("--duration", args->duration, "Override the duration [s]")
      ->check(FiniteNumber() & CLI::Range(0., 1e7));
  c->add_option("--set", args->sets,
                "Override a scenario key before parsing, e.g. --set robot.n=8 (repeatable; a JSON value or a "
                "string)");
  c->add_option("--out", args->out, "Output directory")->capture_default_str();
  AddTraceOptions(c, args->trace);
  return [c, args]() -> int {
    if (!c->parsed()) return -1;
    return DoRun(*args);
  };
}

int RunDefault() {
  RunArgs a;
  a.scenario = "default";
  std::cout << "snakesim: running the default scenario headless\n";
  return DoRun(a);
}

}  // namespace snakesim::app
