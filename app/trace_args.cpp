// The trace options shared by `run`, `sweep` and `reproduce` (app/commands.h TraceArgs).
#include "app/commands.h"
#include "io/input_error.h"

namespace snakesim::app {

RunOptions TraceArgs::options(int default_every) const {
  RunOptions o;
  if (!trace.empty() && trace != "none" && !format.empty() && trace != format)
    throw InputError("--trace " + trace + " and --trace-format " + format + " disagree: give one of them");
  o.write_trace = trace != "none";
  o.trace_format = ParseTraceFormat(!format.empty()                    ? format
                                    : trace.empty() || trace == "none" ? "csv"
                                                                       : trace,
                                    "--trace-format");
  o.trace_every = every > 0 ? every : default_every;
  return o;
}

void AddTraceOptions(CLI::App* c, TraceArgs& t) {
  c->add_option("--trace", t.trace, "none: write no trace (metrics.json only); csv or h5: as --trace-format")
      ->check(CLI::IsMember({"none", "csv", "h5"}));
  c->add_option("--trace-format", t.format,
                "Trace file format: csv (trace.csv, default) or h5 (trace.h5, HDF5: one dataset per column)")
      ->check(CLI::IsMember({"csv", "h5"}));
  c->add_option("--trace-every", t.every, "Write every K-th control step's row (default 1: every step)")
      ->check(CLI::Range(1, 1000000000));
}

}  // namespace snakesim::app
