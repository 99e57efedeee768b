// The trace options shared by `run`, `sweep` and `reproduce` (app/commands.h TraceArgs).
#include "app/commands.h"
#include "io/input_error.h"

namespace snakesim::app {

RunOptions TraceArgs::options(int default_every) const {
  return MakeTraceOptions(trace, format, every, default_every);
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
