#pragma once
// Where traces go: the writer interface every trace writer implements (`run`, `sweep --traces`, `reproduce`,
// the Session's export), and the choice of format. trace.csv is io/trace_csv.h, trace.h5 io/trace_h5.h.
// A writer writes a temporary file next to its target (`*.tmp.<pid>`) and renames it over the target on
// commit(): the trace is complete or absent. Destroying a writer that was not committed removes the
// temporary file.
#include <memory>
#include <string>
#include <vector>

namespace snakesim {

enum class TraceFormat { kCsv, kH5 };

// "csv" or "h5"; throws InputError naming `what` (e.g. "--trace-format") and the value otherwise.
TraceFormat ParseTraceFormat(const std::string& text, const std::string& what = "trace format");
const char* ToString(TraceFormat f);       // "csv", "h5"
const char* TraceFileName(TraceFormat f);  // "trace.csv", "trace.h5"

// What a trace file says about itself besides its rows (trace.h5 keeps it as attributes; trace.csv has
// only the header).
struct TraceMeta {
  int n = 0;                    // links: rows have TraceWidth(n) values in the order of TraceColumns(n)
  std::string scenario_json;    // the scenario document the run used ("" if not known)
  std::string scenario_name;    // Scenario::name
  std::string scenario_source;  // the file it came from
  int trace_every = 1;          // one row per this many control steps
  double control_dt = 0.;       // [s]
  // Columns after TraceColumns(n) (DiagnosisTraceColumns, io/trace_csv.h): rows then have TraceWidth(n) +
  // extra_columns.size() values.
  std::vector<std::string> extra_columns;
};

// Which trace a writer of traces (the Session's export) writes: --trace none, --trace-format, --trace-every.
struct TraceExportOptions {
  bool write_trace = true;
  TraceFormat format = TraceFormat::kCsv;
  int trace_every = 1;  // every k-th control step's row
};

class TraceWriter {
 public:
  virtual ~TraceWriter() = default;
  virtual void row(const double* values) = 0;  // TraceWidth(n) values
  virtual void commit() = 0;                   // complete: throws InputError if the file cannot be written
  const std::string& path() const { return path_; }

 protected:
  explicit TraceWriter(std::string path) : path_(std::move(path)) {}

 private:
  std::string path_;
};

// DIR/trace.csv or DIR/trace.h5 (DIR must exist). Throws InputError naming the file if it cannot be created.
std::unique_ptr<TraceWriter> OpenTraceWriter(TraceFormat format, const std::string& dir,
                                             const TraceMeta& meta);

}  // namespace snakesim
