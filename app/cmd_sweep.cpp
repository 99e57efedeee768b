// `snakesim sweep SCENARIO --param KEY --from A --to B --step S --out DIR`: io/sweep.h runs the scenario for
// each value on all cores and writes DIR/sweep.csv.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "app/commands.h"
#include "app/progress.h"
#include "batch/shard.h"
#include "batch/sweep.h"
#include "io/atomic_file.h"
#include "io/scenario_load.h"

namespace snakesim::app {

namespace {
struct SweepArgs {
  std::string scenario, param, plant, out = "out/sweep";
  double from = 0., to = 0., step = 0., duration = -1.;
  int jobs = 0;
  bool traces = false;
  TraceArgs trace;
  std::string shard;
};

int DoSweep(const SweepArgs& a) {
  // --plant and --duration edit the document (io/scenario_load.h) before each value is written into it.
  ScenarioDocument d = LoadScenarioDocument(a.scenario);
  ScenarioOverrides ov;
  if (!a.plant.empty()) ov.plant = a.plant;
  if (a.duration >= 0.) ov.duration = a.duration;
  ApplyOverrides(d.doc, d.file, ov);
  const std::string& path = d.file;
  const nlohmann::json& doc = d.doc;
  SweepOptions o;
  o.param = a.param;
  o.values = SweepValues(a.from, a.to, a.step);
  o.jobs = a.jobs;
  o.trace = a.trace.options();
  // --trace-format and --trace-every ask for the traces (--traces) themselves.
  const bool traces = a.traces || !a.trace.format.empty() || a.trace.every > 0 ||
                      (!a.trace.trace.empty() && a.trace.trace != "none");
  if (traces) o.runs_dir = (std::filesystem::path(a.out) / "runs").string();
  const ShardSpec shard = a.shard.empty() ? ShardSpec{} : ParseShard(a.shard);
  if (shard.sharded) o.runs = ShardRuns(static_cast<int>(o.values.size()), shard);
  const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::cerr << fmt::format("snakesim sweep: {} runs of {} ({} from {} to {}), {} at a time\n",
                           o.runs ? o.runs->size() : o.values.size(), path, a.param, o.values.front(),
                           o.values.back(), std::min<int>(jobs, o.values.size()));
  const OutputLock lock(a.out, "--out");  // before any simulation
  Progress progress("sweep");
  o.progress = [&progress](int done, int total) { progress.count(done, total); };
  const std::vector<SweepRow> rows = RunSweep(doc, path, o);
  progress.clear();
  const std::string csv = (std::filesystem::path(a.out) / "sweep.csv").string();
  WriteFileAtomically(csv, SweepCsv(a.param, rows));
  if (shard.sharded) {
    ShardManifest m;
    m.command = "sweep";
    m.index = shard.index, m.count = shard.count, m.total = static_cast<int>(o.values.size());
    m.runs = *o.runs;
    std::vector<std::string> keys = {doc.dump(), a.param, a.plant, fmt::format("{}", a.duration),
                                     fmt::format("{}", traces)};
    for (double v : o.values) keys.push_back(fmt::format("{}", v));
    m.fingerprint = ShardFingerprint(keys);
    m.files = {{"sweep.csv", 1}};
    WriteShardManifest(a.out, m);
  }
  int diverged = 0;
  for (const SweepRow& r : rows) diverged += r.metrics.diverged ? 1 : 0;
  std::cout << fmt::format("wrote {} ({} rows, {} diverged)\n", csv, rows.size(), diverged);
  return 0;
}
}  // namespace

Action AddSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* c = app.add_subcommand(
      "sweep", "Run a scenario for a range of values of one numeric key, in parallel; write DIR/sweep.csv");
  c->add_option("scenario", args->scenario, "Scenario file or registered name (e.g. case1_sine)")->required();
  c->add_option("--param", args->param, "Dotted key of the scenario file, e.g. reference.vx")->required();
  c->add_option("--from", args->from, "First value")->required();
  c->add_option("--to", args->to, "Last value (inclusive)")->required();
  c->add_option("--step", args->step, "Step between values (> 0)")->required();
  c->add_option("--out", args->out, "Output directory")->capture_default_str();
  c->add_option("--plant", args->plant, "Override the scenario's plant")
      ->check(CLI::IsMember({"box2d", "model"}));
  c->add_option("--duration", args->duration, "Override the duration [s]")
      ->check(FiniteNumber() & CLI::Range(0., 1e7));
  c->add_option("--jobs", args->jobs, "Parallel runs (default: all cores)")->check(CLI::Range(1, 1024));
  c->add_flag("--traces", args->traces,
              "Also write each run's trace.csv and metrics.json under DIR/runs/NNN/");
  AddTraceOptions(c, args->trace);
  AddShardOption(c, args->shard);
  return [c, args]() -> int {
    if (!c->parsed()) return -1;
    return DoSweep(*args);
  };
}

}  // namespace snakesim::app
