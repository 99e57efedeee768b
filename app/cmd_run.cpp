#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "batch/run.h"
#include "io/scenario_file.h"

namespace snakesim::app {

namespace {
struct RunArgs {
  std::string scenario;
  std::string plant;
  double duration = -1.;
  std::string out = "out";
};

int DoRun(const RunArgs& a) {
  Scenario s = LoadScenario(ResolveScenarioPath(a.scenario));
  if (!a.plant.empty()) s.plant.type = a.plant == "model" ? PlantType::kModel : PlantType::kBox2d;
  if (a.duration >= 0.) s.duration = a.duration;
  const std::string err = ValidateScenario(s);
  if (!err.empty()) throw InputError(s.source + " (with command-line overrides): " + err);
  RunOptions opt;
  opt.out_dir = a.out;
  const RunResult r = RunScenario(s, opt);
  std::cout << SummaryLine(r.metrics, s, r.wall_seconds) << "\n";
  std::cout << "wrote " << r.trace_path << " and " << r.metrics_path << "\n";
  return r.metrics.diverged ? 3 : 0;
}
}  // namespace

Action AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* c =
      app.add_subcommand("run", "Run a scenario headless; write DIR/trace.csv and DIR/metrics.json");
  c->add_option("scenario", args->scenario,
                "Scenario file or registered name (e.g. default, case1_right_turn)")
      ->required();
  c->add_option("--plant", args->plant, "Override the scenario's plant")
      ->check(CLI::IsMember({"box2d", "model"}));
  c->add_option("--duration", args->duration, "Override the duration [s]")
      ->check(FiniteNumber() & CLI::Range(0., 1e7));
  c->add_option("--out", args->out, "Output directory")->capture_default_str();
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
