#pragma once
// The failure atlas (`snakesim atlas SCENARIO`): the scenario run once per failure case × seed ×
// controller, in parallel, to see which joint's failure hurts, how and when.
//   cases: the failure set of batch/failure_set.h: the no-failure baseline; every single joint j of --joints
//   failing in each mode of --modes (default free: passive, no torque) from time t of --times on, until the
//   end; with --pairs every pair i < j of them failing together at t.
// Each run is the scenario file's document with "failures" replaced by the case's ([] for the baseline),
// "seed" by the seed and "controller.type" by the controller (when --controllers is given), parsed by
// ParseScenario like any file (so a controller or mode the file reader does not know is its error).
// With --detectors each run's "diagnosis.detector" is set too (sim/diagnosis_options.h: oracle, none,
// residual), and every detector has its own healthy baseline per seed (a detector's false alarms are its
// own).
// Run order, stable (the shards of batch/shard.h rely on it): for each controller, for each detector (one
// pass without --detectors), for each seed: the failure set's cases in its order.
// A run is tracked when it did not diverge and mean_err_pos ≤ tracked_below [m]; it is recovered by the
// criterion of batch/recovery.h against the baseline of its seed and controller, whose mean e_p after each
// failure time is its row's healthy_windows.
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "batch/failure_set.h"
#include "batch/recovery.h"
#include "sim/metrics.h"
#include "sim/scenario.h"

namespace snakesim {

struct AtlasOptions {
  std::vector<int> joints;                            // 1-based; empty: every joint 1 … n − 1
  std::vector<double> times = {0.};                   // failure times [s], 0 ≤ t < duration
  bool pairs = false;                                 // also every pair of joints
  std::vector<unsigned> seeds;                        // empty: the scenario's seed
  std::vector<std::string> controllers;               // controller.type values; empty: the scenario's
  std::vector<std::string> modes = {"free"};          // failures[].mode values
  std::vector<std::string> detectors;                 // diagnosis.detector values; empty: the scenario's
  double tracked_below = 0.15;                        // [m] mean_err_pos threshold of `tracked`
  double recovered_within = kDefaultRecoveredWithin;  // the recovery criterion's bound (batch/recovery.h)
};

struct AtlasCase {
  std::vector<int> joints;  // 1-based; empty: the baseline
  double time = 0.;         // when they fail [s] (baseline: 0, unused)
  unsigned seed = 1;
  std::string controller;
  std::string mode = "free";
  std::string detector;  // diagnosis.detector; "" without --detectors (the scenario's own, no csv column)
};

struct AtlasPlan {
  std::string name, file;  // the scenario's name and path
  double duration = 0.;
  int n = 0;  // links
  std::vector<int> joints;
  std::vector<double> times;
  std::vector<unsigned> seeds;
  std::vector<std::string> controllers;
  std::vector<std::string> modes;
  std::vector<std::string> detectors;  // empty without --detectors
  bool pairs = false;
  double tracked_below = 0.15;
  double recovered_within = kDefaultRecoveredWithin;
  std::vector<AtlasCase> cases;     // in run order
  std::vector<Scenario> scenarios;  // scenarios[k] runs cases[k]
  std::vector<std::string> docs;    // the documents they were parsed from (JSON text)
};

// Builds and checks every run before anything runs: InputError for an unknown joint, a time outside
// [0, duration), an empty list, an unknown mode or detector ("did you mean"), a bad controller name (the file
// reader's message) or
// --pairs with fewer than two joints. doc is the scenario document after any --set / --duration edits.
AtlasPlan MakeAtlasPlan(const nlohmann::json& doc, const std::string& file, const AtlasOptions& options);

struct AtlasRow {
  AtlasCase c;
  Metrics metrics;
  bool tracked = false;
  bool recovered = false;  // batch/recovery.h; the baseline: not diverged
  double recovery_ratio = std::numeric_limits<double>::quiet_NaN();  // the baseline: 1
  // The baseline only: its mean e_p from each failure time to the end, as (time, mean).
  std::vector<std::pair<double, double>> healthy_windows;
  double wall_seconds = 0.;
};

// Runs plan.cases[k] for every k of `runs` (all when empty) on `jobs` threads (0: all cores); rows in the
// order of runs, recovered marked (MarkRecovered) where their baseline is among them.
std::vector<AtlasRow> RunAtlas(const AtlasPlan& plan, int jobs, const std::vector<int>& runs = {},
                               const std::function<void(int done, int total)>& progress = {});

// Sets recovered and recovery_ratio of every row from the baseline row of its seed, controller and detector
// (rows without theirs: not recovered, ratio NaN). The same rows give the same marks, sharded or not.
void MarkRecovered(std::vector<AtlasRow>& rows, double within);

// atlas.csv: joints ("3", "3;5", "" for the baseline), times (one per joint), mode, seed, controller,
// detector (only when some row has one: an atlas without --detectors keeps its columns), every
// metric of MetricNames(), diverged (0/1), tracked (0/1), recovered (0/1), recovery_ratio, healthy_windows
// ("0:0.116;25:0.12", baseline rows), wall_seconds, divergence (quoted, one line). A header line, then one
// line per row.
std::string AtlasCsv(const std::vector<AtlasRow>& rows);
// Reads atlas.csv back, with or without the detector column (every number as written: the shortest text
// that reads back the same double).
std::vector<AtlasRow> ParseAtlasCsv(const std::string& text, const std::string& file);

// The run list's identity for shards: one string per run (case and document).
std::vector<std::string> AtlasRunKeys(const AtlasPlan& plan);

}  // namespace snakesim
