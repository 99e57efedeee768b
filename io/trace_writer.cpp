#include "io/trace_writer.h"

#include <filesystem>

#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "io/trace_csv.h"
#include "io/trace_h5.h"

namespace snakesim {

namespace {

class CsvTraceWriter final : public TraceWriter {
 public:
  CsvTraceWriter(const std::string& path, const TraceMeta& meta)
      : TraceWriter(path),
        file_(path),
        width_(TraceWidth(meta.n) + static_cast<int>(meta.extra_columns.size())) {
    std::string header = TraceHeader(meta.n);
    header.pop_back();  // its newline
    for (const std::string& c : meta.extra_columns) header += "," + c;
    file_.write(header + "\n");
  }
  void row(const double* v) override { file_.write(TraceLine(v, width_)); }
  void commit() override { file_.commit(); }

 private:
  AtomicFile file_;
  int width_;
};

}  // namespace

TraceFormat ParseTraceFormat(const std::string& text, const std::string& what) {
  if (text == "csv") return TraceFormat::kCsv;
  if (text == "h5") return TraceFormat::kH5;
  throw InputError(what + " = '" + text + "': expected csv or h5");
}

const char* ToString(TraceFormat f) { return f == TraceFormat::kH5 ? "h5" : "csv"; }

const char* TraceFileName(TraceFormat f) { return f == TraceFormat::kH5 ? "trace.h5" : "trace.csv"; }

std::unique_ptr<TraceWriter> OpenTraceWriter(TraceFormat format, const std::string& dir,
                                             const TraceMeta& meta) {
  const std::string path = (std::filesystem::path(dir) / TraceFileName(format)).string();
  if (format == TraceFormat::kH5) return OpenTraceH5(path, meta);
  return std::make_unique<CsvTraceWriter>(path, meta);
}

}  // namespace snakesim
