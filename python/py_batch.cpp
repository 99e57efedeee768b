// snakesim.run, sweep and atlas (python/snakesim/batch.py): batch/run.h, batch/sweep.h and batch/atlas.h on
// a scenario from Python, its overrides through io/scenario_load.h as the commands'.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>

#include "batch/atlas.h"
#include "batch/run.h"
#include "batch/sweep.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/metrics_json.h"
#include "io/scenario_load.h"
#include "py_module.h"
#include "sim/metrics.h"

using namespace pybind11::literals;

namespace snakesim::py_module {

namespace {

// --plant and --duration of `snakesim run` / `sweep`, as the commands apply them (io/scenario_load.h).
ScenarioOverrides PyOverrides(const std::optional<std::string>& plant,
                              const std::optional<double>& duration) {
  ScenarioOverrides o;
  o.plant = plant;
  o.duration = duration;
  return o;
}

py::dict SweepColumns(const std::string& param, const std::vector<SweepRow>& rows) {
  const auto k = static_cast<py::ssize_t>(rows.size());
  py::dict out;
  py::array_t<double> values(k), wall(k);
  py::array_t<bool> diverged(k);
  py::list failed, divergence;
  for (py::ssize_t i = 0; i < k; ++i) {
    const SweepRow& r = rows[i];
    values.mutable_data()[i] = r.value;
    wall.mutable_data()[i] = r.wall_seconds;
    diverged.mutable_data()[i] = r.metrics.diverged;
    std::string f;
    for (int j : r.metrics.failed_joints) f += (f.empty() ? "" : ";") + std::to_string(j);
    failed.append(f);
    divergence.append(r.metrics.divergence);
  }
  out[py::str(param)] = values;
  for (const std::string& name : MetricNames()) {
    py::array_t<double> col(k);
    for (py::ssize_t i = 0; i < k; ++i) col.mutable_data()[i] = rows[i].metrics.get(name);
    out[py::str(name)] = col;
  }
  out["diverged"] = diverged;
  out["failed_joints"] = failed;
  out["wall_seconds"] = wall;
  out["divergence"] = divergence;
  return out;
}

// The columns of atlas.csv (batch/atlas.h) as numpy arrays (joints, times, controller, divergence: lists).
py::dict AtlasColumns(const std::vector<AtlasRow>& rows) {
  const auto k = static_cast<py::ssize_t>(rows.size());
  py::dict out;
  py::list joints, times, mode, controller, detector, divergence;
  py::array_t<long> seed(k);
  py::array_t<bool> diverged(k), tracked(k), recovered(k);
  py::array_t<double> wall(k), ratio(k);
  for (py::ssize_t i = 0; i < k; ++i) {
    const AtlasRow& r = rows[i];
    const FailureCase fc{r.c.joints, r.c.time, r.c.mode};
    joints.append(FailureJointsText(fc)), times.append(FailureTimesText(fc)), mode.append(r.c.mode);
    controller.append(r.c.controller), detector.append(r.c.detector), divergence.append(r.metrics.divergence);
    seed.mutable_data()[i] = r.c.seed;
    diverged.mutable_data()[i] = r.metrics.diverged, tracked.mutable_data()[i] = r.tracked;
    recovered.mutable_data()[i] = r.recovered, ratio.mutable_data()[i] = r.recovery_ratio;
    wall.mutable_data()[i] = r.wall_seconds;
  }
  out["joints"] = joints, out["times"] = times, out["mode"] = mode, out["seed"] = seed;
  out["controller"] = controller;
  const bool with_detector =
      std::any_of(rows.begin(), rows.end(), [](const AtlasRow& r) { return !r.c.detector.empty(); });
  if (with_detector) out["detector"] = detector;  // as atlas.csv: a column only with detectors=
  for (const std::string& name : MetricNames()) {
    py::array_t<double> col(k);
    for (py::ssize_t i = 0; i < k; ++i) col.mutable_data()[i] = rows[i].metrics.get(name);
    out[py::str(name)] = col;
  }
  out["diverged"] = diverged, out["tracked"] = tracked, out["recovered"] = recovered;
  out["recovery_ratio"] = ratio, out["wall_seconds"] = wall, out["divergence"] = divergence;
  return out;
}

// snakesim.run: `snakesim run`'s load, override, parse and trace options (batch/run.h MakeTraceOptions,
// with Python's names for them).
py::tuple PyRun(const py::object& scenario, const std::optional<std::string>& out,
                const std::optional<double>& duration, const std::optional<std::string>& plant,
                const std::optional<std::string>& source, const std::optional<std::string>& trace,
                const std::optional<std::string>& trace_format, const std::optional<int>& trace_every) {
  ScenarioInput in = ScenarioFromPython(scenario, source);
  const ScenarioOverrides ov = PyOverrides(plant, duration);
  ApplyOverrides(in.doc, in.source, ov);
  const Scenario s = ParseValidScenario(in.doc, in.source, !ov.empty());
  if (trace_every && *trace_every < 1)
    throw InputError("trace_every = " + std::to_string(*trace_every) + ": must be >= 1");
  RunOptions o = MakeTraceOptions(trace.value_or(""), trace_format.value_or(""), trace_every.value_or(0), 1,
                                  {"trace", "trace_format", "trace_every"});
  o.out_dir = out.value_or("");
  o.scenario_json = in.doc.dump(2);  // trace.h5's "scenario": the document that ran, overrides included
  RunResult r;
  {
    py::gil_scoped_release unlocked;
    r = RunScenario(s, o);
  }
  py::dict result = JsonText(MetricsJson(r.metrics, s));
  return py::make_tuple(result, r.trace_path, r.metrics_path, r.wall_seconds);
}

void MakeOutDir(const std::string& out) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw InputError(out + ": cannot create output directory (" + ec.message() + ")");
}

py::dict PySweep(const py::object& scenario, const std::string& param, const std::vector<double>& values,
                 const std::optional<std::string>& out, int jobs, const std::optional<double>& duration,
                 const std::optional<std::string>& plant, bool traces,
                 const std::optional<std::string>& source) {
  ScenarioInput in = ScenarioFromPython(scenario, source);
  ApplyOverrides(in.doc, in.source, PyOverrides(plant, duration));
  if (values.empty()) throw InputError("sweep: no values to run");
  if (jobs < 0) throw InputError("sweep: jobs = " + std::to_string(jobs) + ": must be >= 0 (0: every core)");
  SweepOptions o;
  o.param = param;
  o.values = values;
  o.jobs = jobs;
  if (traces) {
    if (!out) throw InputError("sweep: traces=True needs out=DIR (each run writes DIR/runs/NNN/)");
    o.runs_dir = (std::filesystem::path(*out) / "runs").string();
  }
  std::vector<SweepRow> rows;
  {
    py::gil_scoped_release unlocked;
    rows = RunSweep(in.doc, in.source, o);
    if (out) {
      MakeOutDir(*out);
      WriteFileAtomically((std::filesystem::path(*out) / "sweep.csv").string(), SweepCsv(param, rows));
    }
  }
  return SweepColumns(param, rows);
}

py::dict PyAtlas(const py::object& scenario, const AtlasOptions& o, const std::optional<double>& duration,
                 const std::optional<std::string>& out, int jobs, const std::optional<std::string>& source) {
  ScenarioInput in = ScenarioFromPython(scenario, source);
  ApplyOverrides(in.doc, in.source, PyOverrides(std::nullopt, duration));
  if (jobs < 0) throw InputError("atlas: jobs = " + std::to_string(jobs) + ": must be >= 0 (0: every core)");
  const AtlasPlan plan = MakeAtlasPlan(in.doc, in.source, o);
  std::vector<AtlasRow> rows;
  {
    py::gil_scoped_release unlocked;
    rows = RunAtlas(plan, jobs);
    if (out) {
      MakeOutDir(*out);
      WriteFileAtomically((std::filesystem::path(*out) / "atlas.csv").string(), AtlasCsv(rows));
    }
  }
  return AtlasColumns(rows);
}

}  // namespace

void BindBatch(py::module_& m) {
  m.def("_run", &PyRun, "scenario"_a, "out"_a, "duration"_a, "plant"_a, "source"_a, "trace"_a = py::none(),
        "trace_format"_a = py::none(), "trace_every"_a = py::none());
  m.def("sweep_values", &SweepValues, "start"_a, "stop"_a, "step"_a,
        "start, start + step, ... up to stop inclusive (batch/sweep.h: values rounded to 12 digits).");
  m.def("_sweep", &PySweep, "scenario"_a, "param"_a, "values"_a, "out"_a, "jobs"_a, "duration"_a, "plant"_a,
        "traces"_a, "source"_a);
  m.def(
      "_atlas",
      [](const py::object& scenario, const std::vector<int>& joints, const std::vector<double>& times,
         bool pairs, const std::vector<unsigned>& seeds, const std::vector<std::string>& controllers,
         const std::vector<std::string>& modes, const std::vector<std::string>& detectors,
         double tracked_below, double recovered_within, const std::optional<double>& duration,
         const std::optional<std::string>& out, int jobs, const std::optional<std::string>& source) {
        AtlasOptions o;
        o.joints = joints, o.times = times, o.pairs = pairs, o.seeds = seeds, o.controllers = controllers;
        o.tracked_below = tracked_below;
        if (!modes.empty()) o.modes = modes;
        o.detectors = detectors;
        o.recovered_within = recovered_within;
        return PyAtlas(scenario, o, duration, out, jobs, source);
      },
      "scenario"_a, "joints"_a, "times"_a, "pairs"_a, "seeds"_a, "controllers"_a, "modes"_a, "detectors"_a,
      "tracked_below"_a, "recovered_within"_a, "duration"_a, "out"_a, "jobs"_a, "source"_a);
}

}  // namespace snakesim::py_module
