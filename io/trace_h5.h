#pragma once
// trace.h5 (`--trace-format h5`): HDF5 with one plain 1-D float64 dataset per trace.csv column, named as the
// column (io/trace_csv.h TraceColumns), chunked (4096 rows) and uncompressed (trace_h5.cpp says why), with a
// "units" string attribute; the file's attributes: "scenario" (the scenario JSON), "scenario_name",
// "scenario_source", "columns" (the column names in trace.csv's order, comma-separated), "n",
// "trace_every", "control_dt" [s] and "format" = "snakesim trace 1". Readable by h5py, by pandas through
// h5py, and by MATLAB's h5read('trace.h5', '/x_h') / h5readatt('trace.h5', '/', 'scenario').
#include <memory>
#include <string>

#include "io/trace_csv.h"
#include "io/trace_writer.h"

namespace snakesim {

// The unit of a trace column ("s", "m", "rad", "m/s", "rad/s", "N m", "1").
std::string TraceUnit(const std::string& column);

std::unique_ptr<TraceWriter> OpenTraceH5(const std::string& path, const TraceMeta& meta);

// What a trace.h5 says about its run ("" for an attribute it lacks). Throws InputError naming the file when
// it is not HDF5.
struct TraceH5Info {
  std::string scenario_json;  // "scenario": the scenario document the run used
  std::string scenario_name;  // "scenario_name"
};
TraceH5Info ReadTraceH5Info(const std::string& path);

// Reads a trace.h5 (every dataset of the root group; the order of its "columns" attribute). Throws
// InputError naming the file when it is not HDF5, has no 't' dataset or datasets of different lengths.
TraceData LoadTraceH5(const std::string& path);

}  // namespace snakesim
