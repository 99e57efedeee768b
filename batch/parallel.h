#pragma once
// Many headless runs at once (`sweep`, `table`, `reproduce`): one thread per core, results in input order.
#include <functional>
#include <string>
#include <vector>

#include "batch/run.h"
#include "sim/scenario.h"

namespace snakesim {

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

}  // namespace snakesim
