#include "batch/run.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "io/metrics_json.h"
#include "io/trace_csv.h"

namespace snakesim {

RunResult RunScenario(const Scenario& scenario, const RunOptions& options) {
  RunResult res;
  std::unique_ptr<TraceWriter> trace;
  if (!options.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.out_dir, ec);
    if (ec) throw InputError(options.out_dir + ": cannot create output directory (" + ec.message() + ")");
    res.metrics_path = (std::filesystem::path(options.out_dir) / "metrics.json").string();
    if (options.write_trace) {
      TraceMeta meta;
      meta.n = scenario.robot.n;
      meta.scenario_json = options.scenario_json;
      meta.scenario_name = scenario.name;
      meta.scenario_source = scenario.source;
      meta.trace_every = std::max(1, options.trace_every);
      meta.control_dt = scenario.control_dt();
      meta.extra_columns = DiagnosisTraceColumns(scenario);
      trace = OpenTraceWriter(options.trace_format, options.out_dir, meta);
      res.trace_path = trace->path();
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  Simulation sim(scenario);
  MetricsAccumulator acc;
  acc.set_windows(options.err_pos_windows);
  const int base_width = TraceWidth(scenario.robot.n);
  const std::size_t extra = DiagnosisTraceColumns(scenario).size();
  std::vector<double> values(base_width + extra);
  // Simulation time is counted in plant steps (exact); stop at the first control step at or after duration.
  const double t_end = scenario.duration - 0.5 * scenario.plant.dt;
  while (sim.time() < t_end) {
    if (!sim.step()) break;
    acc.add(sim.last_row());
    if (trace && (sim.steps() - 1) % std::max(1, options.trace_every) == 0) {
      TraceValues(sim.last_row(), values.data());
      DiagnosisTraceValues(sim.last_row(), extra, values.data() + base_width);
      trace->row(values.data());
    }
    if (options.on_step && !options.on_step(sim)) break;
    if (sim.diverged()) break;
  }
  res.metrics = acc.finish(sim);
  res.window_err_pos = acc.window_means(sim.time());
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (trace) trace->commit();
  if (!res.metrics_path.empty()) {
    WriteFileAtomically(res.metrics_path, MetricsJson(res.metrics, scenario));
    // A trace of an earlier run into this directory (the other format, or any with --trace none) would sit
    // beside metrics.json as if it were this run's.
    for (TraceFormat f : {TraceFormat::kCsv, TraceFormat::kH5}) {
      const std::filesystem::path p = std::filesystem::path(options.out_dir) / TraceFileName(f);
      std::error_code ec;
      if (p.string() != res.trace_path) std::filesystem::remove(p, ec);
    }
  }
  return res;
}

RunOptions MakeTraceOptions(const std::string& trace, const std::string& format, int every, int default_every,
                            const TraceOptionNames& n) {
  RunOptions o;
  if (!trace.empty() && trace != "none" && trace != "csv" && trace != "h5")
    throw InputError(fmt::format("{} {}: must be none, csv or h5", n.trace, trace));
  if (!trace.empty() && trace != "none" && !format.empty() && trace != format)
    throw InputError(
        fmt::format("{} {} and {} {} disagree: give one of them", n.trace, trace, n.format, format));
  if (every < 0) throw InputError(fmt::format("{} {}: must be >= 1", n.every, every));
  o.write_trace = trace != "none";
  o.trace_format = ParseTraceFormat(!format.empty()                    ? format
                                    : trace.empty() || trace == "none" ? "csv"
                                                                       : trace,
                                    n.format);
  o.trace_every = every > 0 ? every : default_every;
  return o;
}

std::string SummaryLine(const Metrics& m, const Scenario& s, double wall) {
  const double T = m.get("duration");
  std::string line = fmt::format(
      "{} [{}]: {:.4g} s simulated in {:.3g} s ({:.0f}x real time), head travelled {:.3f} m "
      "({:+.3f} m along its initial heading), max |tau| norm {:.3g} N m",
      s.name, ToString(s.plant.type), T, wall, wall > 0. ? T / wall : 0., m.get("head_travel"),
      m.get("forward_progress"), m.get("max_tau_norm"));
  line += fmt::format(
      "; max err x {:.3f} m, y {:.3f} m, theta {:.3f} rad (t = {:.3g} s), mean err theta {:.4f} rad",
      m.get("max_err_x"), m.get("max_err_y"), m.get("max_err_theta"), m.get("t_max_err_theta"),
      m.get("mean_err_theta"));
  if (s.estimator != EstimatorKind::kTruth)
    line += fmt::format("; {} rms est err pos {:.4f} m, phi {:.4f} rad", ToString(s.estimator),
                        m.get("rms_est_err_pos"), m.get("rms_est_err_phi"));
  if (!m.failed_joints.empty()) {
    line += "; failed joints";
    for (int j : m.failed_joints) line += fmt::format(" {}", j);
  }
  if (m.diverged) line += "; DIVERGED: " + m.divergence;
  return line;
}

}  // namespace snakesim
