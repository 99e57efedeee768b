#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <iterator>
#include <memory>

#include "app/commands.h"
#include "app/progress.h"
#include "batch/run.h"
#include "io/atomic_file.h"
#include "io/scenario_edit.h"
#include "io/scenario_file.h"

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
  // --duration before it is parsed: every value gets the file's checks, and trace.h5 keeps the document
  // that ran.
  std::string path;
  nlohmann::json doc;
  if (a.scenario == "-") {
    path = "<stdin>";
    const std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
      throw InputError("<stdin>: no scenario JSON on standard input");
    doc = ParseScenarioJsonText(text, path);
  } else {
    path = ResolveScenarioPath(a.scenario);
    doc = LoadScenarioJson(path);
  }
  const std::string edited = path + " (with command-line overrides)";
  for (const std::string& set : a.sets) {
    const auto [key, value] = ParseAssignment(set);
    SetValueAtPath(doc, key, value, path);
  }
  if (!a.plant.empty()) SetValueAtPath(doc, "plant.type", a.plant, path);
  if (a.duration >= 0.) SetNumberAtPath(doc, "duration", a.duration, path);
  Scenario s = ParseScenario(doc, path);
  if (a.scenario == "-" && !doc.contains("name")) s.name = "stdin";
  const std::string err = ValidateScenario(s);
  if (!err.empty()) throw InputError(edited + ": " + err);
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
