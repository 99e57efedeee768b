#pragma once
// The runs of `snakesim reproduce --out DIR [--quick]` (app/cmd_reproduce.cpp), as data, in run order:
//   1. every paper scenario (assets/scenarios/paper/) on both plants; servo actuation exists only in Box2D,
//      so Section VI's scenario runs on the Box2D plant alone (DIR/runs/<name>.<plant>/, with trace.csv);
//   2. Case 1 (case1_right_turn, case1_sine) with Table I's literal J = 0.22 kg m² (DIR/runs/J0.22/<name>/,
//      with trace.csv);
//   3. a seed spread: case1_right_turn and case2_sine with seeds 2-5 (DIR/runs/seed/<name>.<seed>/);
//   4. Case 2 from the other initial shapes, which the paper does not give (DIR/runs/shape/<name>.<shape>/);
//   5. Fig. 11: case1_sine with reference.vx swept over [0.01, 0.15] in steps of 0.005 (paper Sec. V-E)
//      (DIR/runs/fig11/vx_<v_x>/).
// Every run writes metrics.json; traces are thinned to about kTracePeriod. Quick mode (a smoke test, not the
// report): every run shortened to kQuickDuration, seeds 2-3 and three sweep values.
//
// MakeReproducePlan only reads and checks the scenario files (a bad one stops the command before anything
// runs); RunReproducePlan runs the plan in parallel (batch/parallel.h) and sorts the results into the
// report's ReproduceData (batch/reproduce_report.h). The figures are the command's: they need ui/.
#include <functional>
#include <string>
#include <vector>

#include "batch/reproduce_report.h"
#include "batch/run.h"
#include "sim/scenario.h"

namespace snakesim {

constexpr double kQuickDuration = 4.;  // [s] quick mode's run length (at most)
constexpr double kTracePeriod = 0.01;  // [s] traces keep about one row per this (the figures need no more)

enum class ReproGroup { kCase, kLiteralJ, kSeed, kShape, kSweep };

struct ReproJob {
  ReproGroup group = ReproGroup::kCase;
  Scenario scenario;        // as it will run (plant, J, seed, initial shape, v_x, quick duration)
  RunOptions options;       // out_dir = the plan's out_dir / dir
  std::string dir;          // relative to the output directory
  std::string variant_of;   // J = 0.22, seed and shape runs: the paper scenario they vary
  std::string label;        // shape runs: the initial shape ("serpenoid_plain", "straight")
  double sweep_value = 0.;  // sweep runs: the value of sweep_param
};

struct ReproducePlan {
  std::string out_dir;
  bool quick = false;
  std::string sweep_scenario;  // the paper scenario swept for Fig. 11
  std::string sweep_param;     // its swept key
  std::vector<ReproJob> jobs;  // in run order: cases, J = 0.22, seeds, shapes, sweep
};

// The plan for out_dir; InputError if a paper scenario file is missing or invalid.
ReproducePlan MakeReproducePlan(const std::string& out_dir, bool quick);

// ReproduceData of the plan's results (results[k] is jobs[k]'s): the runs sorted into cases and variants,
// the sweep, quick and sweep_scenario. jobs, command, figures, stats and wall_seconds are left to the caller.
ReproduceData AssembleReproduceData(const ReproducePlan& plan, const std::vector<RunResult>& results);

// Runs the plan on `jobs` threads (0: all cores) and assembles the results; d.jobs = the threads used.
// The first failed run stops the rest and its exception is rethrown.
ReproduceData RunReproducePlan(const ReproducePlan& plan, int jobs,
                               const std::function<void(int done, int total)>& progress = {});

}  // namespace snakesim
