#include "io/sweep.h"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "io/json_reader.h"
#include "io/run.h"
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

void SetValueAtPath(nlohmann::json& doc, const std::string& path, const nlohmann::json& value,
                    const std::string& file) {
  if (path.empty()) throw InputError(file + ": empty key path: give a dotted key such as reference.vx");
  std::vector<std::string> parts;
  for (size_t a = 0;;) {
    const size_t b = path.find('.', a);
    parts.push_back(path.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  nlohmann::json* node = &doc;
  std::string where;
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    if (p.empty()) throw InputError(file + ": '" + path + "': empty part in the key path");
    const std::string parent = where;
    where += (where.empty() ? "" : ".") + p;
    if (node->is_array()) {
      const bool digits = p.find_first_not_of("0123456789") == std::string::npos;
      if (!digits || std::stoul(p) >= node->size())
        throw InputError(fmt::format("{}: '{}': '{}' is an array of {} entries: need an index 0..{}", file,
                                     path, parent, node->size(), node->size() - 1));
      node = &(*node)[std::stoul(p)];
    } else if (node->is_object()) {
      node = &(*node)[p];  // creates a missing key (null)
    } else {
      throw InputError(fmt::format("{}: '{}': '{}' is not an object", file, path, parent));
    }
    if (i + 1 < parts.size() && node->is_null()) *node = nlohmann::json::object();
  }
  const bool same_type =
      node->is_null() || (node->is_number() && value.is_number()) || node->type() == value.type();
  if (!same_type)
    throw InputError(fmt::format("{}: '{}': the scenario has {} = {} there, not a {}", file, path, where,
                                 node->dump(), value.is_number() ? "number" : value.type_name()));
  *node = value;
}

void SetNumberAtPath(nlohmann::json& doc, const std::string& path, double value, const std::string& file) {
  // A whole value is written as a JSON integer, so that integer keys (seed, robot.n) can be swept too; the
  // scenario reader accepts integers wherever it takes a number.
  const bool whole = std::isfinite(value) && value == std::round(value) && std::abs(value) < 9e15;
  SetValueAtPath(doc, path, whole ? nlohmann::json(static_cast<long long>(value)) : nlohmann::json(value),
                 file);
}

std::pair<std::string, nlohmann::json> ParseAssignment(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + text + "': expected KEY=VALUE, e.g. initial.shape=straight");
  const std::string value = text.substr(eq + 1);
  nlohmann::json v;
  try {
    v = nlohmann::json::parse(value);
  } catch (const nlohmann::json::parse_error&) {
    v = value;
  }
  return {text.substr(0, eq), v};
}

std::vector<RunResult> RunScenariosInParallel(const std::vector<Scenario>& scenarios, int jobs_wanted,
                                              const std::vector<RunOptions>& options,
                                              const std::function<void(int, int)>& progress) {
  const int total = static_cast<int>(scenarios.size());
  std::vector<RunResult> results(total);
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = std::max(1, std::min(total, jobs_wanted > 0 ? jobs_wanted : static_cast<int>(hw)));
  std::atomic<int> next{0};
  int done = 0;
  std::mutex mu;
  std::exception_ptr error;
  auto worker = [&]() {
    for (int k; (k = next++) < total;) {
      try {
        results[k] =
            RunScenario(scenarios[k], k < static_cast<int>(options.size()) ? options[k] : RunOptions{});
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        next = total;  // stop handing out work
      }
      std::lock_guard<std::mutex> lock(mu);
      ++done;
      if (progress) progress(done, total);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  return results;
}

std::vector<RunResult> RunScenariosInParallel(const std::vector<Scenario>& scenarios, int jobs,
                                              const std::string& runs_dir,
                                              const std::function<void(int, int)>& progress) {
  std::vector<RunOptions> options(runs_dir.empty() ? 0 : scenarios.size());
  for (size_t k = 0; k < options.size(); ++k)
    options[k].out_dir = (std::filesystem::path(runs_dir) / fmt::format("{:03d}", k)).string();
  return RunScenariosInParallel(scenarios, jobs, options, progress);
}

std::vector<SweepRow> RunSweep(const nlohmann::json& doc, const std::string& file, const SweepOptions& o) {
  std::vector<Scenario> scenarios;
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
    if (o.adjust) o.adjust(s);
    const std::string err = ValidateScenario(s);
    if (!err.empty()) throw InputError(file + ": " + err + at);
    scenarios.push_back(std::move(s));
  }
  const std::vector<RunResult> results = RunScenariosInParallel(scenarios, o.jobs, o.runs_dir, o.progress);
  std::vector<SweepRow> rows;
  for (size_t k = 0; k < results.size(); ++k)
    rows.push_back(SweepRow{o.values[k], results[k].metrics, results[k].wall_seconds});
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
