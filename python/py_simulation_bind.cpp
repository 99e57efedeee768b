// snakesim.Simulation: the class binding of the Session-driven engine (py_simulation.h).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "io/input_error.h"
#include "io/trace_csv.h"
#include "py_module.h"
#include "py_simulation.h"

using namespace pybind11::literals;

namespace snakesim::py_module {

namespace {

using snakesim::pyapi::GainEdits;
using snakesim::pyapi::SimulationCore;

class PySimulation {
 public:
  PySimulation(const py::object& scenario, const std::optional<std::string>& source,
               const std::string& controller) {
    if (controller != "scenario" && controller != "external")
      throw InputError("controller = '" + controller +
                       "': must be 'scenario' (the scenario's controller) or "
                       "'external' (torques from set_torque)");
    ScenarioInput in = ScenarioFromPython(scenario, source);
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

void BindSimulationRun(py::class_<PySimulation>& c) {
  c.def(py::init<const py::object&, const std::optional<std::string>&, const std::string&>(), "scenario"_a,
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
          "The estimator's name.");
}

void BindSimulationState(py::class_<PySimulation>& c) {
  c.def(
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
      .def("failed", &PySimulation::failed, "Which joints are failed now (n-1 bools; index 0 is joint 1).");
}

void BindSimulationInput(py::class_<PySimulation>& c) {
  c.def(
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
          "New gains of the cost-descent controllers (cost_descent, cost_descent_adaptive) from the next "
          "control "
          "step on (sim/controller_gains.h): K_w1, K_w2 (3 numbers), K_phi (n-1), the serpenoid alpha, v, T, "
          "torque_limit (N m; math.inf: none). Checked by CheckGains, the one validator of the window, "
          "scripts "
          "and the scenario file reader (the same messages); unset ones are kept.")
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

}  // namespace

void BindSimulation(py::module_& m) {
  py::class_<PySimulation> c(m, "Simulation", R"doc(
One simulation run, driven step by step: the engine of every snakesim front end (a Session).

Simulation(scenario, source=None, controller="scenario")
  scenario: a dict (the JSON document, see load_scenario) or a scenario name or path.
  source: how messages and metrics()["source"] name a dict (default "<dict>").
  controller: "scenario" (the scenario's controller) or "external" (set_torque's torques).
Arrays are numpy copies. state() and reference() are at t; estimate() and torque() are those of the last
control step [t - T_c, t). Joints are numbered 1 ... n-1 from the head.)doc");
  BindSimulationRun(c);
  BindSimulationState(c);
  BindSimulationInput(c);
}

}  // namespace snakesim::py_module
