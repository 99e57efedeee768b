// snakesim.tune and snakesim.objective (python/snakesim/tune.py): batch/tune.h from Python, with the
// command's protocol, checks and files (the convergence plot is the command's: the module draws nothing).
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include "batch/tune.h"
#include "batch/tune_report.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/scenario_load.h"
#include "json_py.h"
#include "py_module.h"

using namespace pybind11::literals;

namespace snakesim::py_module {

namespace {

// failures: None (the scenario alone) or {"joints": [...] | "all", "times": [...], "modes": [...]}.
void ReadFailures(const py::object& failures, TuneProblem& p) {
  if (failures.is_none()) return;
  if (!py::isinstance<py::dict>(failures))
    throw py::type_error("failures: expected None or a dict with joints, times and modes (lists)");
  const py::dict d = failures.cast<py::dict>();
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k);
    if (key == "joints") {
      if (!(py::isinstance<py::str>(v) && py::str(v).cast<std::string>() == "all"))
        p.failures.joints = v.cast<std::vector<int>>();
    } else if (key == "times") {
      p.failures.times = v.cast<std::vector<double>>();
    } else if (key == "modes") {
      p.failures.modes = v.cast<std::vector<std::string>>();
    } else {
      throw InputError("failures: unknown key '" + key + "' (joints, times, modes)");
    }
  }
  p.has_failure_set = true;
}

TuneProblem MakeProblem(const py::object& scenario, const std::optional<std::string>& source,
                        const py::object& failures, const std::string& objective, const py::dict& maxima,
                        double recovered_within, double penalty, int jobs) {
  ScenarioInput in = ScenarioFromPython(scenario, source);
  ParseValidScenario(in.doc, in.source, false);
  TuneProblem p;
  p.doc = in.doc, p.file = in.source;
  ReadFailures(failures, p);
  p.objective = objective;
  for (const auto& [k, v] : maxima) p.maxima.emplace_back(py::str(k), v.cast<double>());
  p.recovered_within = recovered_within;
  p.divergence_penalty = penalty;
  if (jobs < 0) throw InputError(fmt::format("jobs = {}: must be >= 0 (0: every core)", jobs));
  p.jobs = jobs;
  CheckTuneProblem(p);
  return p;
}

py::object PyObjective(const py::object& scenario, const py::dict& params, const py::object& failures,
                       const std::optional<std::vector<unsigned>>& seeds, const std::string& objective,
                       const py::dict& maxima, double recovered_within, double penalty, int jobs,
                       const std::optional<std::string>& source, bool details) {
  const TuneProblem p =
      MakeProblem(scenario, source, failures, objective, maxima, recovered_within, penalty, jobs);
  std::vector<TuneParam> keys;
  std::vector<double> values;
  for (const auto& [k, v] : params) {
    TuneParam q;
    q.key = py::str(k);
    q.tie = TuneKeyHoldsArray(p.doc, p.file, q.key);
    keys.push_back(q);
    values.push_back(v.cast<double>());
  }
  const nlohmann::json doc = ApplyTuneValues(p.doc, p.file, keys, values);
  std::vector<unsigned> s = seeds.value_or(std::vector<unsigned>{});
  if (s.empty()) s.push_back(ParseValidScenario(p.doc, p.file, false).seed);
  TuneScore score;
  {
    py::gil_scoped_release unlocked;
    score = ScoreTuneRows(p, RunTuneSet(p, doc, s));
  }
  if (!details) return py::float_(score.objective);
  return py::dict("objective"_a = score.objective, "penalty"_a = score.penalty,
                  "mean_err_pos_after_failure"_a = score.mean_after, "healthy_mean_err_pos"_a = score.healthy,
                  "recovered_cells"_a = score.recovered_cells, "cells"_a = score.cells,
                  "diverged"_a = score.diverged, "runs"_a = score.runs);
}

// params: [(key, lo, hi, log, tie)], as python/snakesim/tune.py passes them.
py::object PyTune(const py::object& scenario,
                  const std::vector<std::tuple<std::string, double, double, bool, bool>>& params,
                  const py::object& failures, const std::vector<unsigned>& tune_seeds,
                  const std::vector<unsigned>& eval_seeds, const std::string& objective,
                  const py::dict& maxima, const std::string& optimizer, int budget, double initial_step,
                  bool per_joint, double recovered_within, double penalty, const std::string& out,
                  bool resume, int jobs, const std::optional<std::string>& source) {
  TuneOptions o;
  o.problem = MakeProblem(scenario, source, failures, objective, maxima, recovered_within, penalty, jobs);
  for (const auto& [key, lo, hi, log, tie] : params) o.params.push_back(TuneParam{key, lo, hi, log, tie});
  o.tune_seeds = tune_seeds, o.eval_seeds = eval_seeds;
  o.optimizer = optimizer, o.budget = budget, o.per_joint = per_joint, o.initial_step = initial_step;
  CheckTuneOptions(o);
  PrepareOutputDir(out, "out");
  std::string tune_json;
  {
    py::gil_scoped_release unlocked;
    const OutputLock lock(out, "out");
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<TuneRun> runs = RunTuning(o, out, resume);
    const auto t1 = std::chrono::steady_clock::now();
    const nlohmann::json tuned = TunedDocument(o, runs);
    const TuneEvaluation e = EvaluateTuning(o, tuned);
    TuneReportMeta meta;
    meta.command = "snakesim.tune(...)";
    meta.scenario_file = o.problem.file;
    meta.wall_seconds = std::chrono::duration<double>(t1 - t0).count();
    meta.eval_wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    const std::filesystem::path dir(out);
    WriteFileAtomically((dir / "tuned.json").string(), tuned.dump(2) + "\n");
    tune_json = TuneJson(o, runs, tuned, e, meta).dump();
    WriteFileAtomically((dir / "tune.json").string(), nlohmann::json::parse(tune_json).dump(2) + "\n");
    WriteFileAtomically((dir / "tune.md").string(), TuneMarkdown(o, runs, e, meta));
  }
  return JsonText(tune_json);
}

}  // namespace

void BindTune(py::module_& m) {
  m.def("_objective", &PyObjective, "scenario"_a, "params"_a, "failures"_a, "seeds"_a, "objective"_a,
        "maxima"_a, "recovered_within"_a, "divergence_penalty"_a, "jobs"_a, "source"_a, "details"_a);
  m.def("_tune", &PyTune, "scenario"_a, "params"_a, "failures"_a, "tune_seeds"_a, "eval_seeds"_a,
        "objective"_a, "maxima"_a, "optimizer"_a, "budget"_a, "initial_step"_a, "per_joint"_a,
        "recovered_within"_a, "divergence_penalty"_a, "out"_a, "resume"_a, "jobs"_a, "source"_a);
}

}  // namespace snakesim::py_module
