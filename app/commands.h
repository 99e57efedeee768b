#pragma once
// The snakesim subcommands. Each registers its CLI11 options and returns the exit code when run.
#include <CLI/CLI.hpp>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "batch/run.h"

namespace snakesim::app {

using Action = std::function<int()>;

// A check for numeric options: CLI::Range lets NaN through (every comparison with NaN is false), and inf
// where the range is unbounded. Use as ->check(FiniteNumber() & CLI::Range(lo, hi)).
inline CLI::Validator FiniteNumber() {
  return CLI::Validator(
      [](std::string& v) {
        try {
          size_t used = 0;
          const double x = std::stod(v, &used);
          if (used != v.size()) return std::string("must be a number");
          return std::isfinite(x) ? std::string() : std::string("must be a finite number");
        } catch (const std::exception&) {
          return std::string("must be a number");
        }
      },
      "FINITE");
}

// A list of seeds or joint numbers with ranges, "1-5,8" → 1, 2, 3, 4, 5, 8 (`atlas --seeds`, `tune
// --tune-seeds`, `--eval-seeds`, `--joints`); "" → none. InputError naming `option` for anything else.
std::vector<unsigned> ParseSeedList(const std::string& text, const std::string& option);

// The trace options of every command that writes traces (`run`, `sweep --traces`, `reproduce`):
// `--trace none|csv|h5` (none: no trace; csv, h5: the same as --trace-format), `--trace-format csv|h5`,
// `--trace-every K` (every K-th control step; K >= 1).
struct TraceArgs {
  std::string trace;   // "" (as --trace-format), "none", "csv" or "h5"
  std::string format;  // "" (csv, or the command's default) or --trace-format's value
  int every = 0;       // 0: not given (1, or the command's default)
  // The RunOptions these make (write_trace, trace_format, trace_every); default_every when not given.
  // Throws InputError when --trace and --trace-format disagree.
  RunOptions options(int default_every = 1) const;
};
void AddTraceOptions(CLI::App* c, TraceArgs& t);

// `snakesim run SCENARIO|- [--plant box2d|model] [--duration S] [--set KEY=VALUE …] [--out DIR]
// [--trace none|csv|h5] [--trace-format csv|h5] [--trace-every K]`
Action AddRunCommand(CLI::App& app);
// `snakesim sweep SCENARIO --param KEY --from A --to B --step S [--out DIR] [--plant P] [--jobs N]
// [--traces]`
Action AddSweepCommand(CLI::App& app);
// `snakesim table [SCENARIO…] [--plants box2d,model] [--set KEY=VALUE …] [--out DIR] [--jobs N]`
Action AddTableCommand(CLI::App& app);
// `--shard I/N` of the batch commands (batch/shard.h): the value as given, checked by ParseShard.
inline void AddShardOption(CLI::App* c, std::string& shard) {
  c->add_option("--shard", shard,
                "Run only shard I of N (1 <= I <= N): runs k with k mod N = I - 1; writes DIR/shard.json for "
                "snakesim merge");
}
// `snakesim atlas SCENARIO [--joints all|LIST] [--times LIST] [--pairs] [--seeds LIST] [--controllers LIST]
// [--tracked-below M] [--duration S] [--set KEY=VALUE …] [--out DIR] [--jobs N] [--shard I/N]`
Action AddAtlasCommand(CLI::App& app);
// `snakesim tune SCENARIO --param KEY --range A:B [--log] [--tie] … [failure set, seeds, objective,
// optimiser]`
Action AddTuneCommand(CLI::App& app);
// `snakesim merge SHARD_DIR… --out DIR`
Action AddMergeCommand(CLI::App& app);
// `snakesim bench [--json FILE] [--quick]`
Action AddBenchCommand(CLI::App& app);
// `snakesim soak [--sim-hours H] [--seed S] [--scenario NAME] [--estimator ekf|truth] [--event-period S]`
Action AddSoakCommand(CLI::App& app);
// `snakesim reproduce [--out DIR] [--jobs N] [--quick]`
Action AddReproduceCommand(CLI::App& app);
// What `snakesim` with no subcommand does (the window, or the default scenario headless without a display).
int RunDefault();

}  // namespace snakesim::app
