#pragma once
// Splitting a batch command's run list over machines (`--shard I/N`, a Slurm job array) and putting the
// pieces back together (`snakesim merge SHARD_DIR… --out DIR`).
//
// Every batch command (`sweep`, `table`, `atlas`) builds its whole run list first, in a stable order that
// depends only on its arguments. Shard I of N (1 ≤ I ≤ N) runs the runs k with k mod N = I − 1, so the N
// shards never overlap and never miss a run. A shard writes the command's line files (sweep.csv,
// table.csv + table.md, atlas.csv: a header, then one line per run, in run order) with its own runs only,
// plus DIR/shard.json: the command, I, N, the total run count, the indices of its runs, a fingerprint of
// the whole run list (the shards of one study have the same one) and what the command needs to rebuild its
// summary (atlas.md and its figures). MergeShards checks that the shards belong together and are complete
// and interleaves their lines back into run order, which is exactly the file an unsharded run writes
// (its per-run wall times aside, which are the shards' own).
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/run.h"

namespace snakesim {

struct ShardSpec {
  int index = 1, count = 1;  // I, N
  bool sharded = false;      // --shard was given (a shard writes shard.json and no summary)
};

// "I/N" with integers 1 ≤ I ≤ N ≤ 100000; throws InputError naming --shard and the value otherwise.
ShardSpec ParseShard(const std::string& text);
// The indices k < total with k mod N = I − 1 (every index when not sharded).
std::vector<int> ShardRuns(int total, const ShardSpec& shard);

struct ShardManifest {
  std::string command;  // "sweep", "table", "atlas"
  int index = 1, count = 1, total = 0;
  std::vector<int> runs;                           // the global indices of this shard's runs, increasing
  std::string fingerprint;                         // of the whole run list (ShardFingerprint)
  std::vector<std::pair<std::string, int>> files;  // line files: name, header lines
  nlohmann::json meta = nlohmann::json::object();  // what the command needs to rebuild its summary
};

// A stable 64-bit FNV-1a hash of the items, as 16 hex digits.
std::string ShardFingerprint(const std::vector<std::string>& items);

void WriteShardManifest(const std::string& dir, const ShardManifest& m);  // DIR/shard.json, atomically
ShardManifest ReadShardManifest(const std::string& dir);                  // InputError naming the file

struct MergedShards {
  ShardManifest manifest;                    // the first shard's (index and runs: of the merge)
  std::map<std::string, std::string> files;  // file name → merged content
  std::vector<std::string> dirs;             // the shard directories, in shard order
};

// The results of a shard's runs as a line file (`reproduce`, whose report needs them all): run (the global
// index), wall_seconds, diverged, failed_joints ("2;5"), every metric of MetricNames() (the shortest text
// that reads back the same double) and divergence (quoted, one line). ParseShardResultsCsv reads it back:
// results[i] of runs[i], in the file's order.
std::string ShardResultsCsv(const std::vector<int>& runs, const std::vector<RunResult>& results);
void ParseShardResultsCsv(const std::string& text, const std::string& file, std::vector<int>* runs,
                          std::vector<RunResult>* results);

// Reads DIR/shard.json and the line files of every directory and merges them. InputError (naming the
// directory) when one is not a shard, when they come from different commands or run lists, when a shard is
// missing or given twice, or when a file's line count does not match its runs.
MergedShards MergeShards(const std::vector<std::string>& dirs);

}  // namespace snakesim
