// `snakesim table [SCENARIO…] [--plants box2d,model] [--set KEY=VALUE …] [--out DIR]`: runs each scenario on
// each plant in parallel and writes the measured metrics beside the paper's (io/paper_table.h) to
// DIR/table.md and DIR/table.csv. Without scenarios: every registered paper/ scenario.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/progress.h"
#include "batch/paper_table.h"
#include "batch/parallel.h"
#include "batch/shard.h"
#include "batch/sweep.h"
#include "io/atomic_file.h"
#include "io/scenario_file.h"
#include "io/scenario_load.h"

namespace snakesim::app {

namespace {
struct TableArgs {
  std::vector<std::string> scenarios, sets;
  std::vector<std::string> plants = {"box2d", "model"};
  std::string out = "out/table", shard;
  int jobs = 0;
};

int DoTable(const TableArgs& a) {
  std::vector<std::string> names = a.scenarios;
  if (names.empty())
    for (const std::string& n : ListScenarios())
      if (n.rfind("paper/", 0) == 0) names.push_back(n);
  std::vector<Scenario> runs;
  for (const std::string& name : names) {
    // Each plant's run is the document with --set and plant.type edited in (io/scenario_load.h).
    const ScenarioDocument file = LoadScenarioDocument(name);
    const std::string& path = file.file;
    for (const std::string& plant : a.plants) {
      ScenarioDocument d = file;
      ScenarioOverrides ov;
      ov.add_sets(a.sets);
      ov.plant = plant;
      ApplyOverrides(d.doc, path, ov);
      Scenario s = ParseScenario(d.doc, path);
      if (s.plant.type == PlantType::kModel && s.plant.actuation == Actuation::kServo &&
          a.scenarios.empty()) {
        std::cerr << fmt::format(
            "snakesim table: {} uses servo actuation, which only the box2d plant has: "
            "not run on the model plant\n",
            s.name);
        continue;
      }
      const std::string err = ValidateScenario(s);
      if (!err.empty()) throw InputError(path + " (on the " + plant + " plant): " + err);
      runs.push_back(std::move(s));
    }
  }
  const ShardSpec shard = a.shard.empty() ? ShardSpec{} : ParseShard(a.shard);
  const std::vector<int> mine = ShardRuns(static_cast<int>(runs.size()), shard);
  std::vector<Scenario> chosen;
  for (int k : mine) chosen.push_back(runs[k]);
  const OutputLock lock(a.out, "--out");  // before any simulation
  std::cerr << fmt::format(
      "snakesim table: {} runs{}\n", chosen.size(),
      shard.sharded ? fmt::format(" (shard {}/{} of {} runs)", shard.index, shard.count, runs.size()) : "");
  Progress progress("table");
  const std::vector<RunResult> results =
      chosen.empty() ? std::vector<RunResult>{}
                     : RunScenariosInParallel(chosen, a.jobs, "", [&progress](int done, int total) {
                         progress.count(done, total);
                       });
  progress.clear();
  std::vector<TableRow> rows;
  for (size_t k = 0; k < chosen.size(); ++k)
    rows.push_back(TableRow{chosen[k], results[k].metrics, results[k].wall_seconds});
  const std::string md = TableMarkdown(rows);
  WriteFileAtomically((std::filesystem::path(a.out) / "table.md").string(), md);
  WriteFileAtomically((std::filesystem::path(a.out) / "table.csv").string(), TableCsv(rows));
  if (shard.sharded) {
    ShardManifest m;
    m.command = "table";
    m.index = shard.index, m.count = shard.count, m.total = static_cast<int>(runs.size());
    m.runs = mine;
    std::vector<std::string> keys = names;
    for (const std::string& set : a.sets) keys.push_back("set " + set);
    for (const std::string& p : a.plants) keys.push_back("plant " + p);
    for (const Scenario& s : runs) keys.push_back(s.name + "|" + ToString(s.plant.type) + "|" + s.source);
    m.fingerprint = ShardFingerprint(keys);
    m.files = {{"table.md", 2}, {"table.csv", 1}};
    WriteShardManifest(a.out, m);
  }
  std::cout << md << fmt::format("wrote {}/table.md and {}/table.csv\n", a.out, a.out);
  return 0;
}
}  // namespace

Action AddTableCommand(CLI::App& app) {
  auto args = std::make_shared<TableArgs>();
  CLI::App* c = app.add_subcommand(
      "table",
      "Run scenarios on both plants; write measured metrics beside the paper's to DIR/table.md, table.csv");
  c->add_option("scenarios", args->scenarios, "Scenario files or names (default: every paper/ scenario)");
  c->add_option("--plants", args->plants, "Plants to run on")
      ->delimiter(',')
      ->check(CLI::IsMember({"box2d", "model"}))
      ->capture_default_str();
  c->add_option("--set", args->sets,
                "Override a scenario key, KEY=VALUE (e.g. initial.shape=straight); repeatable");
  c->add_option("--out", args->out, "Output directory")->capture_default_str();
  c->add_option("--jobs", args->jobs, "Parallel runs (default: all cores)")->check(CLI::Range(1, 1024));
  AddShardOption(c, args->shard);
  return [c, args]() -> int {
    if (!c->parsed()) return -1;
    return DoTable(*args);
  };
}

}  // namespace snakesim::app
