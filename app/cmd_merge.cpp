// `snakesim merge SHARD_DIR… --out DIR`: the outputs of `sweep`, `table`, `atlas`, `reproduce` or `tune`'s
// evaluation run with --shard I/N
// (batch/shard.h) combined into the files one unsharded run writes: the line files interleaved back into run
// order, then what the command builds from them (atlas: atlas.md and its figures; sweep --traces: the runs'
// directories DIR/runs/NNN/ copied).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/atlas_output.h"
#include "app/commands.h"
#include "app/reproduce_output.h"
#include "app/tune_output.h"
#include "batch/reproduce_template.h"
#include "batch/shard.h"
#include "io/atomic_file.h"
#include "io/input_error.h"

namespace snakesim::app {

namespace {

namespace fs = std::filesystem;

struct MergeArgs {
  std::vector<std::string> shards;
  std::string out;
};

// The report of reproduce shards: the plan rebuilt for DIR (it only reads the scenario files), the results
// from the shards' reproduce_runs.csv, the figures from the copied traces.
int MergeReproduce(const MergedShards& m, const std::string& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const ReportTemplate report = LoadReproduceTemplate();
  bool quick = false;
  int jobs = 1;
  std::string rest, figure_format = "png";
  try {
    quick = m.manifest.meta.at("quick").get<bool>();
    figure_format = m.manifest.meta.value("figure_format", std::string("png"));
    jobs = m.manifest.meta.at("jobs").get<int>();
    rest = m.manifest.meta.at("command_rest").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(m.dirs[0] + "/shard.json: bad reproduce meta (" + e.what() + ")");
  }
  const ReproducePlan plan = MakeReproducePlan(out, quick);
  if (static_cast<int>(plan.jobs.size()) != m.manifest.total)
    throw InputError(fmt::format("merge: the shards have {} runs, this snakesim's reproduce plan {}",
                                 m.manifest.total, plan.jobs.size()));
  std::vector<int> runs;
  std::vector<RunResult> parsed;
  ParseShardResultsCsv(m.files.at("reproduce_runs.csv"), "reproduce_runs.csv (merged)", &runs, &parsed);
  std::vector<RunResult> results(plan.jobs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    if (runs[i] != static_cast<int>(i)) throw InputError("merge: reproduce_runs.csv: runs out of order");
    results[i] = parsed[i];
  }
  if (runs.size() != plan.jobs.size()) throw InputError("merge: reproduce_runs.csv: runs missing");
  ReproduceData d = AssembleReproduceData(plan, results);
  d.jobs = jobs;
  d.command = "snakesim reproduce --out " + out + rest;
  return WriteReproduceOutputs(d, plan, out, report, t0,
                               figure::ParseFigureFormat(figure_format, "shard.json figure_format"));
}

int DoMerge(const MergeArgs& a) {
  for (const std::string& d : a.shards)
    if (fs::weakly_canonical(d) == fs::weakly_canonical(a.out))
      throw InputError("--out " + a.out + ": is one of the shard directories; merge into another directory");
  const MergedShards m = MergeShards(a.shards);
  const OutputLock lock(a.out, "--out");
  if (m.manifest.command == "tune") return MergeTune(m, a.out);  // eval.csv: the shards' own, as below
  // reproduce_runs.csv is the shards' own (the results the report is rebuilt from), not an output.
  if (m.manifest.command != "reproduce")
    for (const auto& [name, text] : m.files) WriteFileAtomically((fs::path(a.out) / name).string(), text);
  if (m.manifest.command == "sweep" || m.manifest.command == "reproduce") {
    // sweep --traces, reproduce: each shard holds the run directories of its own runs under runs/.
    for (const std::string& d : m.dirs) {
      const fs::path runs = fs::path(d) / "runs";
      if (!fs::is_directory(runs)) continue;
      fs::create_directories(fs::path(a.out) / "runs");
      fs::copy(runs, fs::path(a.out) / "runs",
               fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
  }
  if (m.manifest.command == "reproduce") return MergeReproduce(m, a.out);
  std::string summary;
  int rc = 0;
  if (m.manifest.command == "atlas") {
    std::string error;
    const int figures =
        WriteAtlasReport(a.out, m.files.at("atlas.csv"), AtlasMetaFromJson(m.manifest.meta), &error);
    summary = fmt::format(" and {}/atlas.md ({} figures)", a.out, std::max(0, figures));
    if (figures < 0) std::cerr << "snakesim: merge: figures not drawn: " << error << "\n", rc = 1;
  }
  std::string names;
  for (const auto& [name, text] : m.files) names += (names.empty() ? "" : ", ") + name;
  std::cout << fmt::format("merged {} shard(s) of snakesim {} ({} runs) into {}: {}{}\n", m.dirs.size(),
                           m.manifest.command, m.manifest.total, a.out, names, summary);
  return rc;
}

}  // namespace

Action AddMergeCommand(CLI::App& app) {
  auto a = std::make_shared<MergeArgs>();
  CLI::App* c = app.add_subcommand(
      "merge",
      "Combine the output directories of sweep, table or atlas run with --shard I/N into one run's files");
  c->add_option("shards", a->shards, "The shards' output directories (each with shard.json), all N of them")
      ->required();
  c->add_option("--out", a->out, "Output directory")->required();
  return [c, a]() -> int {
    if (!c->parsed()) return -1;
    return DoMerge(*a);
  };
}

}  // namespace snakesim::app
