#pragma once
// A headless run of a scenario: the loop shared by `snakesim run`, sweeps, tests and benchmarks.
// Streams the trace (trace.csv or trace.h5, io/trace_writer.h; atomically: complete or absent) and writes
// metrics.json at the end.
#include <functional>
#include <string>

#include "io/trace_writer.h"
#include "sim/metrics.h"
#include "sim/scenario.h"

namespace snakesim {

struct RunOptions {
  std::string out_dir;                           // "" writes nothing
  bool write_trace = true;                       // the trace next to metrics.json (false: `--trace none`)
  TraceFormat trace_format = TraceFormat::kCsv;  // trace.csv or trace.h5
  int trace_every = 1;        // write every k-th control step's row (1: all); metrics always use every row
  std::string scenario_json;  // the scenario document, kept in trace.h5's "scenario" attribute ("": none)
  // Called after every control step (for tests); return false to stop early.
  std::function<bool(const Simulation&)> on_step;
};

struct RunResult {
  Metrics metrics;
  double wall_seconds = 0.;
  std::string trace_path, metrics_path;
};

RunResult RunScenario(const Scenario& scenario, const RunOptions& options = {});

// "case1_right_turn [box2d]: 100 s in 0.8 s (125x real time), ..." one line.
std::string SummaryLine(const Metrics& m, const Scenario& s, double wall_seconds);

}  // namespace snakesim
