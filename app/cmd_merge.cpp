// `snakesim merge SHARD_DIR… --out DIR`: the outputs of `sweep`, `table` or `atlas` run with --shard I/N
// (batch/shard.h) combined into the files one unsharded run writes: the line files interleaved back into run
// order, then what the command builds from them (atlas: atlas.md and its figures; sweep --traces: the runs'
// directories DIR/runs/NNN/ copied).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/atlas_output.h"
#include "app/commands.h"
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

int DoMerge(const MergeArgs& a) {
  for (const std::string& d : a.shards)
    if (fs::weakly_canonical(d) == fs::weakly_canonical(a.out))
      throw InputError("--out " + a.out + ": is one of the shard directories; merge into another directory");
  const MergedShards m = MergeShards(a.shards);
  const OutputLock lock(a.out, "--out");
  for (const auto& [name, text] : m.files) WriteFileAtomically((fs::path(a.out) / name).string(), text);
  if (m.manifest.command == "sweep") {
    // sweep --traces: each shard holds runs/NNN/ of its own runs (NNN: the run's index in the whole sweep).
    for (const std::string& d : m.dirs) {
      const fs::path runs = fs::path(d) / "runs";
      if (!fs::is_directory(runs)) continue;
      for (const fs::directory_entry& e : fs::directory_iterator(runs)) {
        const fs::path to = fs::path(a.out) / "runs" / e.path().filename();
        fs::create_directories(to.parent_path());
        fs::copy(e.path(), to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
      }
    }
  }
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
