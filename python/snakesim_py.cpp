// snakesim._snakesim: the C++ half of the Python module `snakesim` (python/snakesim/__init__.py is the
// rest). Scenario documents, the Simulation (a Session driven through its requests, py_simulation.h), and
// the batch functions of batch/run.h and batch/sweep.h. Arrays are numpy copies made when asked for; a step
// copies nothing out.
#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "batch/atlas.h"
#include "batch/run.h"
#include "batch/sweep.h"
#include "io/assets.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/metrics_json.h"
#include "io/scenario_file.h"
#include "io/scenario_json.h"
#include "io/trace_csv.h"
#include "json_py.h"
#include "py_simulation.h"
#include "sim/metrics.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace snakesim::py_module {

using snakesim::pyapi::GainEdits;
using snakesim::pyapi::SimulationCore;

// A scenario given as a name or path (str, os.PathLike) or as its JSON document (dict): the document, the
// name that messages and metrics.json's "source" give it, and the document as Python objects in the file's
// order.
struct ScenarioInput {
  nlohmann::json doc;
  std::string source;
  py::object dict;
};

std::string FsPath(const py::object& p) { return py::str(py::module_::import("os").attr("fspath")(p)); }

ScenarioInput ScenarioDocument(const py::object& scenario, const std::optional<std::string>& source) {
  if (py::isinstance<py::str>(scenario) || py::hasattr(scenario, "__fspath__")) {
    const std::string path = ResolveScenarioPath(FsPath(scenario));
    return {LoadScenarioJson(path), source.value_or(path), snakesim::pyapi::LoadScenarioDict(path)};
  }
  if (py::isinstance<py::dict>(scenario))
    return {snakesim::pyapi::PythonToJson(scenario), source.value_or("<dict>"),
            py::module_::import("copy").attr("deepcopy")(scenario)};
  throw py::type_error("scenario: expected a dict (snakesim.load_scenario) or a scenario name or path, not " +
                       std::string(py::str(py::type::handle_of(scenario).attr("__name__"))));
}

py::object JsonText(const std::string& text) {
  return snakesim::pyapi::JsonToPython(nlohmann::ordered_json::parse(text));
}

py::array_t<double> Array(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<double> Eta(const State& x) {
  py::array_t<double> a(x.q.size() + x.qd.size());
  double* p = a.mutable_data();
  p = std::copy(x.q.data(), x.q.data() + x.q.size(), p);
  std::copy(x.qd.data(), x.qd.data() + x.qd.size(), p);
  return a;
}

// Scenario overrides of `snakesim run` / `snakesim sweep`: --plant and --duration.
void Override(Scenario& s, const std::optional<std::string>& plant, const std::optional<double>& duration) {
  if (plant) {
    if (*plant != "box2d" && *plant != "model")
      throw InputError("plant = '" + *plant + "': must be 'box2d' or 'model'");
    s.plant.type = *plant == "model" ? PlantType::kModel : PlantType::kBox2d;
  }
  if (duration) {
    if (!std::isfinite(*duration) || *duration < 0. || *duration > 1e7)
      throw InputError("duration = " + std::to_string(*duration) + ": must be a number from 0 to 1e7");
    s.duration = *duration;
  }
}

class PySimulation {
 public:
  PySimulation(const py::object& scenario, const std::optional<std::string>& source,
               const std::string& controller) {
    if (controller != "scenario" && controller != "external")
      throw InputError("controller = '" + controller +
                       "': must be 'scenario' (the scenario's controller) or "
                       "'external' (torques from set_torque)");
    ScenarioInput in = ScenarioDocument(scenario, source);
    dict_ = in.dict;
    core_ =
        std::make_unique<SimulationCore>(std::move(in.doc), std::move(in.source), controller == "external");
  }

  SimulationCore& core() { return *core_; }
  const Simulation& sim() const { return core_->session().sim(); }
  int n() const { return core_->scenario().robot.n; }

  int joint_index(int joint) const {  // 1-based, as in files, trace columns and the app
    const int joints = core_->joints();
    if (joint < 1 || joint > joints)
      throw py::index_error("joint " + std::to_string(joint) + ": joints are numbered 1 to " +
                            std::to_string(joints) + " from the head (n = " + std::to_string(n()) +
                            " links)");
    return joint - 1;
  }

  py::array_t<double> estimate() const {
    const TraceRow& r = sim().last_row();
    if (sim().steps() == 0 || r.estimate.q.size() == 0) return Eta(sim().true_state());
    return Eta(r.estimate);
  }

  py::array_t<double> torque(bool commanded) const {
    const Eigen::VectorXd& tau = commanded ? sim().last_row().tau_cmd : sim().last_row().tau;
    if (sim().steps() == 0 || tau.size() == 0) return Array(Eigen::VectorXd::Zero(core_->joints()));
    return Array(tau);
  }

  py::array_t<bool> failed() const {
    py::array_t<bool> a(core_->joints());
    for (int i = 0; i < core_->joints(); ++i) a.mutable_data()[i] = core_->session().joint_failed(i);
    return a;
  }

  py::object run(double duration, bool record) {
    if (!std::isfinite(duration) || duration < 0.)
      throw py::value_error("run: duration = " + std::to_string(duration) +
                            ": must be a finite number >= 0 [s]");
    if (!record) {
      py::gil_scoped_release unlocked;
      core_->run(duration);
      return py::none();
    }
    const long rows = core_->steps_for(duration);
    const std::vector<std::string> names = TraceColumns(n());
    py::array_t<double> table({static_cast<py::ssize_t>(names.size()), static_cast<py::ssize_t>(rows)});
    double* data = table.mutable_data();
    long done = 0;
    {
      py::gil_scoped_release unlocked;
      done = core_->run(duration, data, rows);
    }
    py::dict out;
    for (size_t c = 0; c < names.size(); ++c)
      out[py::str(names[c])] =
          py::object(table[py::make_tuple(static_cast<py::ssize_t>(c), py::slice(0, done, 1))]);
    return std::move(out);
  }

  py::dict gains() const {
    const ControllerGains g = core_->session().gains();
    const SerpenoidParams& sp = g.serpenoid;
    return py::dict("K_w1"_a = Array(g.K_w1), "K_w2"_a = Array(g.K_w2), "K_phi"_a = Array(g.K_phi_for(n())),
                    "alpha"_a = sp.alpha, "v"_a = sp.v, "T"_a = sp.T, "torque_limit"_a = g.torque_limit);
  }

  py::object document() const { return py::module_::import("copy").attr("deepcopy")(dict_); }

 private:
  std::unique_ptr<SimulationCore> core_;
  py::object dict_;  // the document as given (or as the file has it), for the scenario property
};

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
  py::list joints, times, controller, divergence;
  py::array_t<long> seed(k);
  py::array_t<bool> diverged(k), tracked(k);
  py::array_t<double> wall(k);
  for (py::ssize_t i = 0; i < k; ++i) {
    const AtlasRow& r = rows[i];
    std::string j, t;
    for (size_t a = 0; a < r.c.joints.size(); ++a) {
      j += (a ? ";" : "") + std::to_string(r.c.joints[a]);
      t += (a ? ";" : "") + fmt::format("{}", r.c.time);
    }
    joints.append(j), times.append(t), controller.append(r.c.controller),
        divergence.append(r.metrics.divergence);
    seed.mutable_data()[i] = r.c.seed;
    diverged.mutable_data()[i] = r.metrics.diverged, tracked.mutable_data()[i] = r.tracked;
    wall.mutable_data()[i] = r.wall_seconds;
  }
  out["joints"] = joints, out["times"] = times, out["seed"] = seed, out["controller"] = controller;
  for (const std::string& name : MetricNames()) {
    py::array_t<double> col(k);
    for (py::ssize_t i = 0; i < k; ++i) col.mutable_data()[i] = rows[i].metrics.get(name);
    out[py::str(name)] = col;
  }
  out["diverged"] = diverged, out["tracked"] = tracked, out["wall_seconds"] = wall;
  out["divergence"] = divergence;
  return out;
}

}  // namespace snakesim::py_module

PYBIND11_MODULE(_snakesim, m) {
  using namespace snakesim;
  using namespace snakesim::py_module;
  m.doc() = "snakesim's engine (C++): scenarios, Simulation, run, sweep. Import `snakesim`, not this.";
  // Bad input (a scenario key, a value, a file): the file reader's message, as a ValueError.
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  m.def("assets_dir", &AssetsDir, "The directory holding scenarios/ (io/assets.h).");
  m.def("list_scenarios", &ListScenarios, "Registered scenario names, sorted.");
  m.def("scenario_path", &ResolveScenarioPath, "name_or_path"_a,
        "The file a scenario name or path resolves to.");
  m.def(
      "load_scenario",
      [](const py::object& name_or_path) {
        const std::string path = ResolveScenarioPath(FsPath(name_or_path));
        ParseScenario(LoadScenarioJson(path), path);  // a bad file fails here, with the reader's message
        return snakesim::pyapi::LoadScenarioDict(path);
      },
      "name_or_path"_a,
      "The scenario file's JSON document as a dict (checked by the file reader). Change it and pass it to "
      "Simulation, run or sweep.");
  m.def(
      "check_scenario",
      [](const py::object& scenario, const std::optional<std::string>& source) {
        const ScenarioInput in = ScenarioDocument(scenario, source);
        ParseScenario(in.doc, in.source);
      },
      "scenario"_a, "source"_a = py::none(),
      "Raises InputError (a ValueError) with the file reader's message if the scenario is not valid.");
  m.def("trace_columns", &TraceColumns, "n"_a, "The columns of trace.csv for n links, in order.");
  m.def("metric_names", &MetricNames, "Every metric of metrics.json, in order.");
  m.def(
      "_read_trace_csv",
      [](const std::string& path) {
        TraceData d;
        {
          py::gil_scoped_release unlocked;
          d = LoadTrace(path);
        }
        py::dict out;
        for (const std::string& c : d.columns) {
          const std::vector<double>& v = d.values.at(c);
          py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
          std::copy(v.begin(), v.end(), a.mutable_data());
          out[py::str(c)] = a;
        }
        return out;
      },
      "path"_a);

  m.def(
      "_run",
      [](const py::object& scenario, const std::optional<std::string>& out,
         const std::optional<double>& duration, const std::optional<std::string>& plant,
         const std::optional<std::string>& source, const std::optional<std::string>& trace,
         const std::string& trace_format, int trace_every) {
        const ScenarioInput in = ScenarioDocument(scenario, source);
        Scenario s = ParseScenario(in.doc, in.source);
        Override(s, plant, duration);
        const std::string err = ValidateScenario(s);
        if (!err.empty()) throw InputError(s.source + " (with overrides): " + err);
        RunOptions o;
        o.out_dir = out.value_or("");
        // The trace options of `snakesim run`: trace = "none" | "csv" | "h5" (--trace), trace_format
        // (--trace-format), trace_every (--trace-every).
        if (trace && *trace != "none" && *trace != "csv" && *trace != "h5")
          throw InputError("trace = '" + *trace + "': must be 'none', 'csv' or 'h5'");
        if (trace && *trace != "none" && *trace != trace_format && trace_format != "csv")
          throw InputError("trace = '" + *trace + "' and trace_format = '" + trace_format + "' disagree");
        if (trace_every < 1)
          throw InputError("trace_every = " + std::to_string(trace_every) + ": must be >= 1");
        o.write_trace = !trace || *trace != "none";
        o.trace_format = ParseTraceFormat(trace && *trace != "none" ? *trace : trace_format, "trace_format");
        o.trace_every = trace_every;
        o.scenario_json = ScenarioToJson(s).dump(2);  // trace.h5's "scenario": as run, overrides included
        RunResult r;
        {
          py::gil_scoped_release unlocked;
          r = RunScenario(s, o);
        }
        py::dict result = JsonText(MetricsJson(r.metrics, s));
        return py::make_tuple(result, r.trace_path, r.metrics_path, r.wall_seconds);
      },
      "scenario"_a, "out"_a, "duration"_a, "plant"_a, "source"_a, "trace"_a = py::none(),
      "trace_format"_a = "csv", "trace_every"_a = 1);

  m.def("sweep_values", &SweepValues, "start"_a, "stop"_a, "step"_a,
        "start, start + step, ... up to stop inclusive (batch/sweep.h: values rounded to 12 digits).");
  m.def(
      "_sweep",
      [](const py::object& scenario, const std::string& param, const std::vector<double>& values,
         const std::optional<std::string>& out, int jobs, const std::optional<double>& duration,
         const std::optional<std::string>& plant, bool traces, const std::optional<std::string>& source) {
        const ScenarioInput in = ScenarioDocument(scenario, source);
        if (values.empty()) throw InputError("sweep: no values to run");
        if (jobs < 0)
          throw InputError("sweep: jobs = " + std::to_string(jobs) + ": must be >= 0 (0: every core)");
        SweepOptions o;
        o.param = param;
        o.values = values;
        o.jobs = jobs;
        if (traces) {
          if (!out) throw InputError("sweep: traces=True needs out=DIR (each run writes DIR/runs/NNN/)");
          o.runs_dir = (std::filesystem::path(*out) / "runs").string();
        }
        o.adjust = [plant, duration](Scenario& s) { Override(s, plant, duration); };
        std::vector<SweepRow> rows;
        {
          py::gil_scoped_release unlocked;
          rows = RunSweep(in.doc, in.source, o);
          if (out) {
            std::error_code ec;
            std::filesystem::create_directories(*out, ec);
            if (ec) throw InputError(*out + ": cannot create output directory (" + ec.message() + ")");
            WriteFileAtomically((std::filesystem::path(*out) / "sweep.csv").string(), SweepCsv(param, rows));
          }
        }
        return SweepColumns(param, rows);
      },
      "scenario"_a, "param"_a, "values"_a, "out"_a, "jobs"_a, "duration"_a, "plant"_a, "traces"_a,
      "source"_a);

  m.def(
      "_atlas",
      [](const py::object& scenario, const std::vector<int>& joints, const std::vector<double>& times,
         bool pairs, const std::vector<unsigned>& seeds, const std::vector<std::string>& controllers,
         double tracked_below, const std::optional<double>& duration, const std::optional<std::string>& out,
         int jobs, const std::optional<std::string>& source) {
        ScenarioInput in = ScenarioDocument(scenario, source);
        if (jobs < 0)
          throw InputError("atlas: jobs = " + std::to_string(jobs) + ": must be >= 0 (0: every core)");
        if (duration) {
          if (!std::isfinite(*duration) || *duration < 0. || *duration > 1e7)
            throw InputError("duration = " + std::to_string(*duration) + ": must be a number from 0 to 1e7");
          in.doc["duration"] = *duration;
        }
        AtlasOptions o;
        o.joints = joints, o.times = times, o.pairs = pairs, o.seeds = seeds, o.controllers = controllers;
        o.tracked_below = tracked_below;
        const AtlasPlan plan = MakeAtlasPlan(in.doc, in.source, o);
        std::vector<AtlasRow> rows;
        {
          py::gil_scoped_release unlocked;
          rows = RunAtlas(plan, jobs);
          if (out) {
            std::error_code ec;
            std::filesystem::create_directories(*out, ec);
            if (ec) throw InputError(*out + ": cannot create output directory (" + ec.message() + ")");
            WriteFileAtomically((std::filesystem::path(*out) / "atlas.csv").string(), AtlasCsv(rows));
          }
        }
        return AtlasColumns(rows);
      },
      "scenario"_a, "joints"_a, "times"_a, "pairs"_a, "seeds"_a, "controllers"_a, "tracked_below"_a,
      "duration"_a, "out"_a, "jobs"_a, "source"_a);

  py::class_<PySimulation>(m, "Simulation", R"doc(
One simulation run, driven step by step: the engine of every snakesim front end (a Session).

Simulation(scenario, source=None, controller="scenario")
  scenario: a dict (the JSON document, see load_scenario) or a scenario name or path.
  source: how messages and metrics()["source"] name a dict (default "<dict>").
  controller: "scenario" (the scenario's controller) or "external" (set_torque's torques).
Arrays are numpy copies. state() and reference() are at t; estimate() and torque() are those of the last
control step [t - T_c, t). Joints are numbered 1 ... n-1 from the head.)doc")
      .def(py::init<const py::object&, const std::optional<std::string>&, const std::string&>(), "scenario"_a,
           "source"_a = py::none(), "controller"_a = "scenario")
      .def(
          "step", [](PySimulation& s) { return s.core().step(); },
          "One control step. Returns False once the run has diverged (see divergence).")
      .def("run", &PySimulation::run, "duration"_a, "record"_a = false,
           "Control steps until `duration` more seconds are simulated (the first step at or after; the rule "
           "of "
           "`snakesim run`), or a divergence. record=True returns the trace of these steps: a dict of numpy "
           "arrays, one per trace.csv column.")
      .def(
          "reset", [](PySimulation& s) { s.core().reset(); },
          "Back to t = 0, as the app's reset: the live gains and the reference mode are kept, joints failed "
          "by "
          "fail_joint work again (the scenario's own failures apply).")
      .def_property_readonly(
          "t", [](const PySimulation& s) { return s.sim().time(); }, "Simulated time [s].")
      .def_property_readonly(
          "steps", [](const PySimulation& s) { return s.sim().steps(); }, "Control steps taken.")
      .def_property_readonly("n", &PySimulation::n, "Links.")
      .def_property_readonly(
          "control_dt", [](PySimulation& s) { return s.core().session().control_dt(); },
          "Control period [s].")
      .def_property_readonly(
          "diverged", [](const PySimulation& s) { return s.sim().diverged(); },
          "Whether the run has diverged.")
      .def_property_readonly(
          "divergence", [](const PySimulation& s) { return s.sim().divergence_message(); },
          "Why the run diverged ('' if it has not).")
      .def_property_readonly(
          "scenario", [](const PySimulation& s) { return s.document(); },
          "The scenario's JSON document (a copy).")
      .def_property_readonly(
          "source", [](PySimulation& s) { return s.core().source(); },
          "The scenario's file, or the given source.")
      .def_property_readonly(
          "controller", [](PySimulation& s) { return s.core().session().controller_name(); },
          "The controller's name.")
      .def_property_readonly(
          "estimator", [](PySimulation& s) { return s.core().session().estimator_name(); },
          "The estimator's name.")
      .def(
          "state", [](const PySimulation& s) { return Eta(s.sim().true_state()); },
          "The true state at t: eta = [q; qdot], q = [x_h, y_h, theta_1, phi_1 ... phi_{n-1}] (2(n+2) "
          "values).")
      .def("estimate", &PySimulation::estimate,
           "The estimate [q; qdot] the controller used in the last control step (before the first: the "
           "initial "
           "state, where every estimator starts).")
      .def(
          "reference", [](PySimulation& s) { return Array(s.core().reference_now()); },
          "The head reference w^r(t) = [x_h^r, y_h^r, theta_h^r] at t.")
      .def("torque", &PySimulation::torque, "commanded"_a = false,
           "Joint torques of the last control step (n-1, N m): applied to the plant, or with commanded=True "
           "what "
           "the controller commanded (before noise and servos). Zeros before the first step.")
      .def("failed", &PySimulation::failed, "Which joints are failed now (n-1 bools; index 0 is joint 1).")
      .def(
          "fail_joint", [](PySimulation& s, int j) { s.core().set_joint_failed(s.joint_index(j), true); },
          "joint"_a,
          "Fail joint `joint` (1 ... n-1) from the next control step on: it becomes passive (tau = 0).")
      .def(
          "repair_joint", [](PySimulation& s, int j) { s.core().set_joint_failed(s.joint_index(j), false); },
          "joint"_a, "Repair joint `joint` (1 ... n-1) from the next control step on.")
      .def(
          "set_gains",
          [](PySimulation& s, std::optional<std::vector<double>> K_w1,
             std::optional<std::vector<double>> K_w2, std::optional<std::vector<double>> K_phi,
             std::optional<double> alpha, std::optional<double> v, std::optional<double> T,
             std::optional<double> torque_limit) {
            GainEdits e{std::move(K_w1), std::move(K_w2), std::move(K_phi), alpha, v, T, torque_limit};
            s.core().set_gains(e);
          },
          py::kw_only(), "K_w1"_a = py::none(), "K_w2"_a = py::none(), "K_phi"_a = py::none(),
          "alpha"_a = py::none(), "v"_a = py::none(), "T"_a = py::none(), "torque_limit"_a = py::none(),
          "New gains of the cost_descent controller from the next control step on (sim/controller_gains.h): "
          "K_w1, K_w2 (3 numbers), K_phi (n-1), the serpenoid alpha, v, T, torque_limit (N m; math.inf: "
          "none). "
          "Checked by the file reader as controller.gains.* / controller.serpenoid.*; unset ones are kept.")
      .def("gains", &PySimulation::gains, "The controller's gains now (a dict with set_gains' keys).")
      .def(
          "set_operator_command",
          [](PySimulation& s, double speed, double turn_rate, bool restart) {
            s.core().set_operator_command(speed, turn_rate, restart);
          },
          "speed"_a, "turn_rate"_a = 0., "restart"_a = false,
          "Steer with the operator reference (a unicycle: speed u [m/s], turn rate omega [rad/s]); the first "
          "call switches to it, restarted at the head's pose (restart=True restarts it there again).")
      .def(
          "set_target", [](PySimulation& s, double x, double y) { s.core().set_target(x, y); }, "x"_a, "y"_a,
          "Steer the operator reference towards the world point (x, y) [m].")
      .def(
          "set_torque",
          [](PySimulation& s, const Eigen::VectorXd& tau) {
            if (tau.size() != s.core().joints())
              throw py::value_error("set_torque: " + std::to_string(tau.size()) +
                                    " torques, expected n - 1 = " + std::to_string(s.core().joints()));
            if (!tau.allFinite()) throw py::value_error("set_torque: torques must be finite");
            s.core().set_torque(tau);
          },
          "tau"_a,
          "controller='external' only: the joint torques (n-1, N m) commanded from the next control step on.")
      .def(
          "metrics", [](PySimulation& s) { return JsonText(s.core().metrics_json()); },
          "The metrics of the run so far: a dict with the keys of metrics.json.")
      .def(
          "export",
          [](PySimulation& s, const py::object& where) {
            const std::string dir = FsPath(where);
            s.core().export_to(dir);
            return py::make_tuple((std::filesystem::path(dir) / "trace.csv").string(),
                                  (std::filesystem::path(dir) / "metrics.json").string());
          },
          "dir"_a,
          "Write dir/trace.csv and dir/metrics.json of the run so far (the formats of `snakesim run`).");
}
