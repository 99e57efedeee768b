#include "batch/tune_objective.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "batch/parallel.h"
#include "io/input_error.h"
#include "io/json_reader.h"
#include "io/scenario_file.h"

namespace snakesim {

namespace {

void CheckMetricName(const std::string& name, const std::string& what, bool recovery_names) {
  std::vector<std::string> known = MetricNames();
  if (recovery_names) known.insert(known.begin(), {"recovered", "recovery_ratio"});
  if (std::find(known.begin(), known.end(), name) != known.end()) return;
  // A name that contains what was typed ("tau" → max_tau_norm), else the nearest by edit distance.
  std::string best;
  int best_d = 1 << 30;
  for (const std::string& k : known)
    if (!name.empty() && k.find(name) != std::string::npos && best.empty()) best = k, best_d = -1;
  for (const std::string& k : known)
    if (const int d = EditDistance(name, k); d < best_d) best_d = d, best = k;
  throw InputError(fmt::format("{} {}: not a metric{} (did you mean '{}'?)", what, name,
                               recovery_names ? " nor recovered / recovery_ratio" : "", best));
}

double Mean(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0.;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// A constraint's metric: NAME itself, or max_NAME for a per-step quantity (`--max tau_norm=5`: the trace's
// ‖τ‖ at every step ≤ 5, i.e. max_tau_norm ≤ 5).
// healthy_NAME: the same over the healthy runs only (the baselines), `--max healthy_mean_err_pos=0.08`.
std::string ConstraintMetric(std::string name) {
  if (name.rfind("healthy_", 0) == 0) name = name.substr(8);
  const std::vector<std::string>& known = MetricNames();
  if (std::find(known.begin(), known.end(), name) == known.end() &&
      std::find(known.begin(), known.end(), "max_" + name) != known.end())
    return "max_" + name;
  return name;
}

}  // namespace

void CheckTuneProblem(const TuneProblem& p) {
  CheckMetricName(p.objective, "--objective", true);
  for (const auto& [name, limit] : p.maxima) {
    CheckMetricName(ConstraintMetric(name), "--max", false);
    if (name.rfind("healthy_", 0) == 0 && !p.has_failure_set)
      throw InputError("--max " + name +
                       ": healthy runs are the failure set's baselines: give a failure set");
    if (!(limit > 0.) || !std::isfinite(limit))
      throw InputError(fmt::format("--max {}={}: the bound must be a finite number > 0", name, limit));
  }
  if (!(p.divergence_penalty > 0.) || !std::isfinite(p.divergence_penalty))
    throw InputError(
        fmt::format("--divergence-penalty {}: must be a finite number > 0", p.divergence_penalty));
  if ((p.objective == "recovered" || p.objective == "recovery_ratio") && !p.has_failure_set)
    throw InputError("--objective " + p.objective + ": needs a failure set (--joints, --times or --modes)");
}

AtlasPlan MakeTuneSetPlan(const TuneProblem& p, const nlohmann::json& doc,
                          const std::vector<unsigned>& seeds) {
  if (p.has_failure_set) {
    AtlasOptions o;
    o.joints = p.failures.joints, o.times = p.failures.times, o.modes = p.failures.modes;
    o.pairs = p.failures.pairs, o.seeds = seeds, o.recovered_within = p.recovered_within;
    return MakeAtlasPlan(doc, p.file, o);
  }
  // The scenario alone: its own failures, one run per seed (as an atlas of baselines: no windows).
  AtlasPlan plan;
  plan.file = p.file;
  plan.recovered_within = p.recovered_within;
  plan.seeds = seeds;
  for (unsigned seed : seeds) {
    nlohmann::json d = doc;
    d["seed"] = seed;
    Scenario s = ParseScenario(d, p.file);
    if (const std::string err = ValidateScenario(s); !err.empty()) throw InputError(p.file + ": " + err);
    plan.name = s.name, plan.duration = s.duration, plan.n = s.robot.n;
    plan.cases.push_back(AtlasCase{{}, 0., seed, ToString(s.controller), "free", ""});
    plan.scenarios.push_back(std::move(s));
    plan.docs.push_back(d.dump());
  }
  return plan;
}

std::vector<AtlasRow> RunTuneSet(const TuneProblem& p, const nlohmann::json& doc,
                                 const std::vector<unsigned>& seeds) {
  const AtlasPlan plan = MakeTuneSetPlan(p, doc, seeds);
  if (p.observe)
    for (const Scenario& s : plan.scenarios) p.observe(s);
  return RunAtlas(plan, p.jobs);
}

std::vector<TuneCell> TuneCells(const std::vector<AtlasRow>& rows) {
  std::vector<TuneCell> cells;
  std::vector<std::vector<double>> after;
  for (const AtlasRow& r : rows) {
    if (r.c.joints.empty()) continue;
    auto it = std::find_if(cells.begin(), cells.end(), [&](const TuneCell& c) {
      return c.c.joints == r.c.joints && c.c.time == r.c.time && c.c.mode == r.c.mode;
    });
    if (it == cells.end()) {
      cells.push_back(TuneCell{FailureCase{r.c.joints, r.c.time, r.c.mode}});
      after.emplace_back();
      it = cells.end() - 1;
    }
    ++it->seeds;
    it->recovered += r.recovered ? 1 : 0;
    it->diverged += r.metrics.diverged ? 1 : 0;
    after[it - cells.begin()].push_back(r.metrics.get("mean_err_pos_after_failure"));
  }
  for (size_t k = 0; k < cells.size(); ++k) cells[k].mean_after = Mean(after[k]);
  return cells;
}

TuneScore ScoreTuneRows(const TuneProblem& p, const std::vector<AtlasRow>& rows) {
  TuneScore s;
  std::vector<double> values, after, healthy;
  const double P = p.divergence_penalty;
  for (const AtlasRow& r : rows) {
    ++s.runs;
    s.diverged += r.metrics.diverged ? 1 : 0;
    const bool failure_run = !p.has_failure_set || !r.c.joints.empty();
    if (p.has_failure_set && r.c.joints.empty() && !r.metrics.diverged)
      healthy.push_back(r.metrics.get("mean_err_pos"));
    if (!failure_run) continue;
    if (const double a = r.metrics.get("mean_err_pos_after_failure"); std::isfinite(a)) after.push_back(a);
    if (p.objective == "recovery_ratio")
      values.push_back(std::min(r.recovery_ratio, P));
    else if (p.objective != "recovered") {
      const double v = r.metrics.get(p.objective);
      if (r.metrics.diverged)
        values.push_back(P);
      else if (!std::isfinite(v))
        throw InputError(
            fmt::format("--objective {}: not defined for a run of {} (seed {}{}): {}", p.objective, p.file,
                        r.c.seed, r.c.joints.empty() ? ", no failure" : "",
                        p.objective == "mean_err_pos_after_failure"
                            ? "the run has no failure: give a failure set (--joints, --times) or "
                              "another --objective such as mean_err_pos"
                            : "the metric is NaN"));
      else
        values.push_back(v);
    }
  }
  for (const TuneCell& c : TuneCells(rows))
    ++s.cells, s.recovered_cells += CellRecovers(c.recovered, c.seeds);
  s.mean_after = Mean(after);
  s.healthy = Mean(healthy);
  const double value = p.objective == "recovered"
                           ? (s.cells > 0 ? -static_cast<double>(s.recovered_cells) / s.cells : 0.)
                           : Mean(values);
  for (const auto& [name, limit] : p.maxima) {
    double worst = 0.;
    const bool healthy_only = name.rfind("healthy_", 0) == 0;
    for (const AtlasRow& r : rows) {
      if (healthy_only && !(p.has_failure_set && r.c.joints.empty())) continue;
      const double v = r.metrics.get(ConstraintMetric(name));
      worst = std::max(worst,
                       r.metrics.diverged || !std::isfinite(v) ? std::numeric_limits<double>::infinity() : v);
    }
    s.maxima.push_back(worst);
    s.penalty += P * std::min(1e6, std::max(0., worst / limit - 1.));
  }
  s.objective = value + s.penalty;
  return s;
}

}  // namespace snakesim
