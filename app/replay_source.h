#pragma once
// What `snakesim replay` and `render --trace` open: DIR (its trace.h5, else trace.csv, as `run`, `sweep
// --traces`, `reproduce` and an export write them) or a trace file, and the scenario that drew it (the
// robot's geometry): --scenario if given, else the `source` file or the `scenario` name of metrics.json
// beside the trace, else the default scenario with the trace's n.
#include <string>

#include "session/session.h"

namespace snakesim::app {

struct ReplaySource {
  std::string trace;          // the trace file
  Scenario scenario;          // the robot to draw
  std::string scenario_from;  // where the scenario came from, for the message
};

// Throws InputError naming the path when there is no trace to read.
ReplaySource ResolveReplay(const std::string& path, const std::string& scenario_override);
// A Session holding the trace as its record (session/timeline.h LoadRecord); returns the row count.
long LoadReplay(const ReplaySource& r, Session& s);

}  // namespace snakesim::app
