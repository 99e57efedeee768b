#include "batch/sweep.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "batch/parallel.h"
#include "io/json_reader.h"
#include "io/scenario_edit.h"
#include "io/scenario_file.h"

namespace snakesim {

std::vector<double> SweepValues(double from, double to, double step) {
  if (!std::isfinite(from) || !std::isfinite(to) || !std::isfinite(step))
    throw InputError("sweep: --from, --to and --step must be finite numbers");
  if (!(step > 0.)) throw InputError(fmt::format("sweep: --step = {}: must be > 0", step));
  if (to < from) throw InputError(fmt::format("sweep: --to = {} is below --from = {}", to, from));
  const double count = std::floor((to - from) / step + 1e-9) + 1.;
  if (count > 100000.) throw InputError(fmt::format("sweep: {} values: at most 100000", count));
  std::vector<double> v;
  for (long k = 0; k < static_cast<long>(count); ++k)
    v.push_back(std::stod(fmt::format("{:.12g}", from + static_cast<double>(k) * step)));
  return v;
}

std::vector<SweepRow> RunSweep(const nlohmann::json& doc, const std::string& file, const SweepOptions& o) {
  std::vector<Scenario> scenarios;
  std::vector<RunOptions> options;
  for (double v : o.values) {
    nlohmann::json d = doc;
    SetNumberAtPath(d, o.param, v, file);
    const std::string at = fmt::format(" (sweeping {} = {})", o.param, v);
    Scenario s;
    try {
      s = ParseScenario(d, file);
    } catch (const InputError& e) {
      throw InputError(e.what() + at);
    }
    const std::string err = ValidateScenario(s);
    if (!err.empty()) throw InputError(file + ": " + err + at);
    if (!o.runs_dir.empty()) {
      RunOptions ro = o.trace;
      ro.on_step = nullptr;
      ro.out_dir = (std::filesystem::path(o.runs_dir) / fmt::format("{:03d}", scenarios.size())).string();
      ro.scenario_json = d.dump(2);
      options.push_back(std::move(ro));
    }
    scenarios.push_back(std::move(s));
  }
  std::vector<int> runs;
  if (o.runs)
    runs = *o.runs;
  else
    for (size_t k = 0; k < scenarios.size(); ++k) runs.push_back(static_cast<int>(k));
  std::vector<Scenario> chosen;
  std::vector<RunOptions> chosen_options;
  for (int k : runs) {
    chosen.push_back(scenarios.at(k));
    if (!options.empty()) chosen_options.push_back(options.at(k));
  }
  const std::vector<RunResult> results = RunScenariosInParallel(chosen, o.jobs, chosen_options, o.progress);
  std::vector<SweepRow> rows;
  for (size_t i = 0; i < results.size(); ++i)
    rows.push_back(SweepRow{o.values[runs[i]], results[i].metrics, results[i].wall_seconds});
  return rows;
}

std::string SweepCsv(const std::string& param, const std::vector<SweepRow>& rows) {
  std::string out = param;
  for (const std::string& k : MetricNames()) out += "," + k;
  out += ",diverged,failed_joints,wall_seconds,divergence\n";
  for (const SweepRow& r : rows) {
    out += fmt::format("{}", r.value);
    for (const std::string& k : MetricNames()) out += fmt::format(",{}", r.metrics.get(k));
    std::string failed;
    for (int j : r.metrics.failed_joints) failed += (failed.empty() ? "" : ";") + std::to_string(j);
    std::string msg = r.metrics.divergence;
    for (size_t p = 0; (p = msg.find('"', p)) != std::string::npos; p += 2) msg.insert(p, "\"");
    out += fmt::format(",{},{},{:.3f},\"{}\"\n", r.metrics.diverged ? 1 : 0, failed, r.wall_seconds, msg);
  }
  return out;
}

}  // namespace snakesim
