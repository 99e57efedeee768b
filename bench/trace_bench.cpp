#include "bench/trace_bench.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "batch/run.h"
#include "io/scenario_file.h"

namespace snakesim::bench {

std::vector<Figure> TraceFigures(const BenchOptions& o) {
  namespace fs = std::filesystem;
  const char* const name = "case1_right_turn_truth";
  Scenario s = LoadScenario(ResolveScenarioPath(name));
  s.duration = o.trace_seconds;
  const fs::path dir = fs::temp_directory_path() / ("snakesim_bench_trace_" + std::to_string(::getpid()));
  const auto run = [&](bool trace, TraceFormat f, double* bytes, double* cpu) {
    fs::remove_all(dir);
    RunOptions ro;
    ro.out_dir = dir.string();
    ro.write_trace = trace;
    ro.trace_format = f;
    const double t0 = WallSeconds(), c0 = ThreadSeconds();
    const RunResult r = RunScenario(s, ro);
    const double wall = WallSeconds() - t0;
    if (cpu) *cpu = ThreadSeconds() - c0;
    if (bytes) *bytes = static_cast<double>(fs::file_size(r.trace_path));
    return wall;
  };
  std::vector<Figure> out;
  const double scale = 100. / o.trace_seconds / 1e6;
  double csv_bytes = 0., h5_bytes = 0.;
  run(true, TraceFormat::kCsv, &csv_bytes, nullptr);
  std::vector<double> none, h5, none_cpu, h5_cpu;
  for (int r = 0; r < std::max(1, (o.repeats + 1) / 2); ++r) {
    double c = 0.;
    none.push_back(run(false, TraceFormat::kCsv, nullptr, &c));
    none_cpu.push_back(c);
    h5.push_back(run(true, TraceFormat::kH5, &h5_bytes, &c));
    h5_cpu.push_back(c);
  }
  fs::remove_all(dir);
  out.push_back(MakeFigure("trace_mb_100s.csv", csv_bytes * scale, "MB"));
  out.push_back(MakeFigure("trace_mb_100s.h5", h5_bytes * scale, "MB"));
  out.push_back(MakeFigure("run_wall_ratio_trace", Median(h5) / Median(none), "x", 1.3));
  // The same in the thread's CPU time (what one core spends; the wall ratio also counts waiting for the
  // disk and for other jobs on a shared machine).
  out.push_back(MakeFigure("run_cpu_ratio_trace", Median(h5_cpu) / Median(none_cpu), "x"));
  return out;
}

}  // namespace snakesim::bench
