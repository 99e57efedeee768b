#pragma once
// Parameter sweeps: the same scenario run for a range of values of one numeric key, in parallel.
//   snakesim sweep case1_sine --param reference.vx --from 0.01 --to 0.15 --step 0.005 --out DIR
// The key is a dotted path into the scenario's JSON document ("reference.vx", "initial.theta_1",
// "controller.gains.K_w2.0" for an array entry). Each value is written into the document, which is then
// parsed by ParseScenario like any file, so every key that a scenario file accepts can be swept and gets the
// same validation. DIR/sweep.csv has one row per value with every metric; diverged runs are kept and marked.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/run.h"
#include "sim/metrics.h"
#include "sim/scenario.h"

namespace snakesim {

// from, from + step, …, up to to (inclusive, within 1e-9 step); each value rounded to 12 significant digits
// so that 0.01 + 28 × 0.005 prints as 0.15. Throws InputError for step <= 0, to < from or > 100000 values.
std::vector<double> SweepValues(double from, double to, double step);

// Sets doc[path] = value, creating missing objects on the way. Throws InputError naming `file` and the path
// if a part of it is not an object (or, for a numeric part, an array index in range), or if the key already
// holds something other than a number.
void SetNumberAtPath(nlohmann::json& doc, const std::string& path, double value, const std::string& file);
// The same for any JSON value; an existing value must have the same JSON type (number, string, bool, …).
void SetValueAtPath(nlohmann::json& doc, const std::string& path, const nlohmann::json& value,
                    const std::string& file);
// "key.path=value" → (path, value): the value is read as JSON ("0.1", "true", "\"straight\"") or, failing
// that, as a string ("straight"). Throws InputError without '='.
std::pair<std::string, nlohmann::json> ParseAssignment(const std::string& text);

// Runs the scenarios on `jobs` threads (0 = all cores), in any order; results in the scenarios' order. With
// runs_dir, run k writes under runs_dir/NNN/. The first exception stops the rest and is rethrown.
std::vector<RunResult> RunScenariosInParallel(const std::vector<Scenario>& scenarios, int jobs,
                                              const std::string& runs_dir = "",
                                              const std::function<void(int done, int total)>& progress = {});
// The same with the options of each run (options[k] for run k; missing entries: RunOptions{}, nothing
// written). on_step callbacks run on the worker threads.
std::vector<RunResult> RunScenariosInParallel(const std::vector<Scenario>& scenarios, int jobs,
                                              const std::vector<RunOptions>& options,
                                              const std::function<void(int done, int total)>& progress = {});

struct SweepOptions {
  std::string param;  // dotted key path
  std::vector<double> values;
  int jobs = 0;          // threads; 0 = std::thread::hardware_concurrency()
  std::string runs_dir;  // if set, each run writes trace.csv and metrics.json under runs_dir/NNN/
  std::function<void(Scenario&)> adjust;              // applied after parsing (command-line overrides)
  std::function<void(int done, int total)> progress;  // called from worker threads, serialised
};

struct SweepRow {
  double value = 0.;
  Metrics metrics;
  double wall_seconds = 0.;
};

// Parses every scenario first (a bad value stops the sweep before anything runs), then runs them.
std::vector<SweepRow> RunSweep(const nlohmann::json& doc, const std::string& file,
                               const SweepOptions& options);

// sweep.csv: the parameter, every metric of MetricNames(), diverged (0/1), failed_joints ("2;5"),
// wall_seconds, divergence (quoted message).
std::string SweepCsv(const std::string& param, const std::vector<SweepRow>& rows);

}  // namespace snakesim
