// `snakesim atlas SCENARIO [--joints all|LIST] [--times LIST] [--pairs] [--seeds LIST] [--controllers LIST]
// [--modes LIST] [--detectors LIST] [--tracked-below M] [--recovered-within X] [--duration S] [--set
// KEY=VALUE …] [--out DIR]
// [--jobs N] [--shard I/N]`: the failure
// atlas of batch/atlas.h, in parallel; writes DIR/atlas.csv and DIR/atlas.md with its heatmaps DIR/fig/*.png
// (app/atlas_output.h). With --shard only DIR/atlas.csv of its runs and DIR/shard.json (snakesim merge).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "app/atlas_output.h"
#include "app/commands.h"
#include "app/progress.h"
#include "batch/atlas.h"
#include "batch/shard.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/scenario_load.h"
#include "sim/failures.h"

namespace snakesim::app {

namespace {

namespace fs = std::filesystem;

struct AtlasArgs {
  std::string scenario, joints = "all", out = "out/atlas", shard;
  std::vector<double> times = {0.};
  std::string seeds;
  std::vector<std::string> controllers, sets, modes = {"free"}, detectors;
  bool pairs = false;
  double tracked_below = 0.15, recovered_within = kDefaultRecoveredWithin, duration = -1.;
  int jobs = 0;
};

std::vector<int> AtlasParseJoints(const std::string& text) {
  std::vector<int> joints;
  if (text == "all") return joints;
  size_t p = 0;
  while (p <= text.size()) {
    size_t q = text.find(',', p);
    if (q == std::string::npos) q = text.size();
    const std::string item = text.substr(p, q - p);
    size_t used = 0;
    long j = 0;
    try {
      j = std::stol(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size())
      throw InputError("--joints " + text + ": '" + item +
                       "' is not a joint number (give 'all' or e.g. 2,5)");
    joints.push_back(static_cast<int>(std::clamp(j, -1000000L, 1000000L)));
    p = q + 1;
  }
  return joints;
}

// The command line that describes the study (without --out, --jobs and --shard, which do not change it).
std::string AtlasCommandLine(const AtlasArgs& a) {
  std::string c = "snakesim atlas " + a.scenario + " --joints " + a.joints + " --times ";
  for (size_t i = 0; i < a.times.size(); ++i) c += fmt::format("{}{}", i ? "," : "", a.times[i]);
  if (a.pairs) c += " --pairs";
  if (!a.seeds.empty()) c += " --seeds " + a.seeds;
  if (!a.controllers.empty()) {
    c += " --controllers ";
    for (size_t i = 0; i < a.controllers.size(); ++i) c += (i ? "," : "") + a.controllers[i];
  }
  if (a.modes != std::vector<std::string>{"free"}) {
    c += " --modes ";
    for (size_t i = 0; i < a.modes.size(); ++i) c += (i ? "," : "") + a.modes[i];
  }
  if (!a.detectors.empty()) {
    c += " --detectors ";
    for (size_t i = 0; i < a.detectors.size(); ++i) c += (i ? "," : "") + a.detectors[i];
  }
  if (a.duration >= 0.) c += fmt::format(" --duration {}", a.duration);
  for (const std::string& s : a.sets) c += " --set " + s;
  c += fmt::format(" --tracked-below {}", a.tracked_below);
  if (a.recovered_within != kDefaultRecoveredWithin)
    c += fmt::format(" --recovered-within {}", a.recovered_within);
  return c;
}

int DoAtlas(const AtlasArgs& a) {
  ScenarioDocument d = LoadScenarioDocument(a.scenario);
  ScenarioOverrides ov;
  ov.add_sets(a.sets);
  if (a.duration >= 0.) ov.duration = a.duration;
  ApplyOverrides(d.doc, d.file, ov);
  const std::string& path = d.file;
  const nlohmann::json& doc = d.doc;
  AtlasOptions o;
  o.joints = AtlasParseJoints(a.joints);
  o.times = a.times;
  o.pairs = a.pairs;
  o.seeds = ParseSeedList(a.seeds, "--seeds");
  o.controllers = a.controllers;
  o.modes = a.modes;
  o.detectors = a.detectors;
  o.tracked_below = a.tracked_below;
  o.recovered_within = a.recovered_within;
  const ShardSpec shard = a.shard.empty() ? ShardSpec{} : ParseShard(a.shard);
  const AtlasPlan plan = MakeAtlasPlan(doc, path, o);  // every run checked before anything runs
  const std::vector<int> runs = ShardRuns(static_cast<int>(plan.cases.size()), shard);
  const OutputLock lock(a.out, "--out");  // before any simulation
  const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::cerr << fmt::format(
      "snakesim atlas: {} runs of {} ({} joints x {} times x {} mode(s){}, {} seed(s), {} "
      "controller(s){}){}, "
      "{} at a time\n",
      runs.size(), path, plan.joints.size(), plan.times.size(), plan.modes.size(),
      plan.pairs ? " and pairs" : "", plan.seeds.size(), plan.controllers.size(),
      plan.detectors.empty() ? "" : fmt::format(", {} detector(s)", plan.detectors.size()),
      shard.sharded ? fmt::format(": shard {}/{} of {} runs", shard.index, shard.count, plan.cases.size())
                    : "",
      std::max(1, std::min<int>(jobs, static_cast<int>(runs.size()))));
  Progress progress("atlas");
  const std::vector<AtlasRow> rows =
      runs.empty()
          ? std::vector<AtlasRow>{}
          : RunAtlas(plan, a.jobs, runs, [&progress](int done, int total) { progress.count(done, total); });
  progress.clear();
  const std::string csv = AtlasCsv(rows);
  WriteFileAtomically((fs::path(a.out) / "atlas.csv").string(), csv);
  int tracked = 0, diverged = 0, recovered = 0;
  for (const AtlasRow& r : rows)
    tracked += r.tracked, diverged += r.metrics.diverged, recovered += !r.c.joints.empty() && r.recovered;
  AtlasReportMeta meta;
  meta.name = plan.name, meta.file = a.scenario, meta.duration = plan.duration;
  meta.tracked_below = plan.tracked_below, meta.command = AtlasCommandLine(a);
  meta.recovered_within = plan.recovered_within;
  if (shard.sharded) {
    ShardManifest m;
    m.command = "atlas";
    m.index = shard.index, m.count = shard.count, m.total = static_cast<int>(plan.cases.size());
    m.runs = runs;
    m.fingerprint = ShardFingerprint(AtlasRunKeys(plan));
    m.files = {{"atlas.csv", 1}};
    m.meta = AtlasMetaJson(meta);
    WriteShardManifest(a.out, m);
    std::cout << fmt::format(
        "wrote {}/atlas.csv and {}/shard.json (shard {}/{}: {} of {} runs, {} tracked, {} "
        "diverged); combine the shards with snakesim merge\n",
        a.out, a.out, shard.index, shard.count, rows.size(), plan.cases.size(), tracked, diverged);
    return 0;
  }
  std::string error;
  const int figures = WriteAtlasReport(a.out, csv, meta, &error);
  std::cout << fmt::format(
      "wrote {}/atlas.csv ({} runs, {} tracked, {} failed runs recovered, {} diverged) and {}/atlas.md ({} "
      "figures)\n",
      a.out, rows.size(), tracked, recovered, diverged, a.out, std::max(0, figures));
  if (figures < 0) {
    std::cerr << "snakesim: atlas: figures not drawn: " << error << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

Action AddAtlasCommand(CLI::App& app) {
  auto a = std::make_shared<AtlasArgs>();
  CLI::App* c = app.add_subcommand("atlas",
                                   "Run a scenario once per joint failure (and pair) x failure time x seed x "
                                   "controller, plus the baseline, "
                                   "in parallel; write DIR/atlas.csv and DIR/atlas.md with heatmaps");
  c->add_option("scenario", a->scenario, "Scenario file or registered name (e.g. case2_right_turn)")
      ->required();
  c->add_option("--joints", a->joints, "Joints to fail (1-based from the head): all, or a list such as 2,5")
      ->capture_default_str();
  c->add_option("--times", a->times, "Failure times [s], e.g. 0,25,50 (each in [0, duration))")
      ->delimiter(',')
      ->check(FiniteNumber())
      ->capture_default_str();
  c->add_flag("--pairs", a->pairs, "Also every pair of the joints failing together");
  c->add_option("--seeds", a->seeds, "Noise seeds, e.g. 1,2,3 or 1-10 (default: the scenario's)");
  c->add_option("--controllers", a->controllers,
                "controller.type values to run, e.g. cost_descent (default: the scenario's)")
      ->delimiter(',');
  c->add_option("--modes", a->modes,
                "Failure modes, e.g. free,locked,weak (" + NameList(FailureModes()) + "; docs/scenarios.md)")
      ->delimiter(',')
      ->capture_default_str();
  c->add_option("--detectors", a->detectors,
                "diagnosis.detector values, e.g. oracle,residual,none (oracle, none, residual): each its own "
                "runs and healthy baselines, a detector column and a section per detector (default: the "
                "scenario's, no column)")
      ->delimiter(',');
  c->add_option("--recovered-within", a->recovered_within,
                "A run is recovered when not diverged and its mean e_pos after the failure is at most this x "
                "the same seed's healthy run's over the same time; a cell when >= 70 % of its seeds are")
      ->check(FiniteNumber() & CLI::Range(1., 1e6))
      ->capture_default_str();
  c->add_option("--tracked-below", a->tracked_below,
                "A run is tracked when not diverged and mean_err_pos <= this [m]")
      ->check(FiniteNumber() & CLI::Range(0., 1e6))
      ->capture_default_str();
  c->add_option("--duration", a->duration, "Override the duration [s]")
      ->check(FiniteNumber() & CLI::Range(0., 1e7));
  c->add_option("--set", a->sets,
                "Override a scenario key, KEY=VALUE (e.g. estimator.type=truth); repeatable");
  c->add_option("--out", a->out, "Output directory")->capture_default_str();
  c->add_option("--jobs", a->jobs, "Parallel runs (default: all cores)")->check(CLI::Range(1, 1024));
  AddShardOption(c, a->shard);
  return [c, a]() -> int {
    if (!c->parsed()) return -1;
    return DoAtlas(*a);
  };
}

}  // namespace snakesim::app
