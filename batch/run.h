#pragma once
// A headless run of a scenario: the loop shared by `snakesim run`, sweeps, tests and benchmarks.
// Streams the trace (trace.csv or trace.h5, io/trace_writer.h; atomically: complete or absent) and writes
// metrics.json at the end.
#include <functional>
#include <string>
#include <vector>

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
  // Also the mean e_p from each of these times to the end (MetricsAccumulator::set_windows): RunResult's
  // window_err_pos, the healthy run's side of the recovery criterion (batch/recovery.h).
  std::vector<double> err_pos_windows;
  // Called after every control step (for tests); return false to stop early.
  std::function<bool(const Simulation&)> on_step;
};

struct RunResult {
  Metrics metrics;
  std::vector<double> window_err_pos;  // one per RunOptions::err_pos_windows
  double wall_seconds = 0.;
  std::string trace_path, metrics_path;
};

RunResult RunScenario(const Scenario& scenario, const RunOptions& options = {});

// The trace options' one rule, for `run`, `sweep --traces`, `reproduce` and Python's run: trace is "" (not
// given), "none" (no trace), "csv" or "h5" (the same as the format); format "" (not given: csv), "csv" or
// "h5"; every 0 (not given: default_every) or >= 1. A trace and a format that disagree are an InputError
// naming both ("--trace h5 and --trace-format csv disagree: give one of them"), as are bad values.
struct TraceOptionNames {
  const char *trace = "--trace", *format = "--trace-format", *every = "--trace-every";
};
RunOptions MakeTraceOptions(const std::string& trace, const std::string& format, int every,
                            int default_every = 1, const TraceOptionNames& names = {});

// "case1_right_turn [box2d]: 100 s in 0.8 s (125x real time), ..." one line.
std::string SummaryLine(const Metrics& m, const Scenario& s, double wall_seconds);

}  // namespace snakesim
