#pragma once
// Parameter sweeps: the same scenario run for a range of values of one numeric key, in parallel.
//   snakesim sweep case1_sine --param reference.vx --from 0.01 --to 0.15 --step 0.005 --out DIR
// The key is a dotted path into the scenario's JSON document ("reference.vx", "initial.theta_1",
// "controller.gains.K_w2.0" for an array entry). Each value is written into the document, which is then
// parsed by ParseScenario like any file, so every key that a scenario file accepts can be swept and gets the
// same validation (command-line overrides edit the document before, io/scenario_load.h). DIR/sweep.csv has
// one row per value with every metric; diverged runs are kept and marked.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "batch/run.h"
#include "sim/metrics.h"
#include "sim/scenario.h"

namespace snakesim {

// from, from + step, …, up to to (inclusive, within 1e-9 step); each value rounded to 12 significant digits
// so that 0.01 + 28 × 0.005 prints as 0.15. Throws InputError for step <= 0, to < from or > 100000 values.
std::vector<double> SweepValues(double from, double to, double step);

struct SweepOptions {
  std::string param;  // dotted key path
  std::vector<double> values;
  int jobs = 0;          // threads; 0 = std::thread::hardware_concurrency()
  std::string runs_dir;  // if set, each run writes trace.csv and metrics.json under runs_dir/NNN/
  RunOptions trace;      // with runs_dir: write_trace, trace_format and trace_every of those runs
  std::optional<std::vector<int>> runs;  // if set: only these indices of values (a shard, batch/shard.h)
  std::function<void(int done, int total)> progress;  // called from worker threads, serialised
};

struct SweepRow {
  double value = 0.;
  Metrics metrics;
  double wall_seconds = 0.;
};

// Parses every scenario first (a bad value stops the sweep before anything runs), then runs them (only
// options.runs when given: rows in that order, runs_dir/NNN/ numbered by the index in values).
std::vector<SweepRow> RunSweep(const nlohmann::json& doc, const std::string& file,
                               const SweepOptions& options);

// sweep.csv: the parameter, every metric of MetricNames(), diverged (0/1), failed_joints ("2;5"),
// wall_seconds, divergence (quoted message).
std::string SweepCsv(const std::string& param, const std::vector<SweepRow>& rows);

}  // namespace snakesim
