// snakesim._snakesim: the C++ half of the Python module `snakesim` (python/snakesim/__init__.py is the
// rest). Scenario documents (here), the Simulation (a Session driven through its requests, py_simulation.h;
// bound in py_simulation_bind.cpp), and the batch functions of batch/ (py_batch.cpp, py_tune.cpp). Arrays are
// numpy copies made when asked for; a step copies nothing out.
#include <pybind11/stl.h>

#include <string>

#include "io/assets.h"
#include "io/input_error.h"
#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "json_py.h"
#include "py_module.h"
#include "sim/angles.h"
#include "sim/metrics.h"

using namespace pybind11::literals;

namespace snakesim::py_module {

std::string FsPath(const py::object& p) { return py::str(py::module_::import("os").attr("fspath")(p)); }

ScenarioInput ScenarioFromPython(const py::object& scenario, const std::optional<std::string>& source) {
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
void BindScenarioFunctions(py::module_& m) {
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
        const ScenarioInput in = ScenarioFromPython(scenario, source);
        ParseScenario(in.doc, in.source);
      },
      "scenario"_a, "source"_a = py::none(),
      "Raises InputError (a ValueError) with the file reader's message if the scenario is not valid.");
  m.def("trace_columns", &TraceColumns, "n"_a, "The columns of trace.csv for n links, in order.");
  m.def("metric_names", &MetricNames, "Every metric of metrics.json, in order.");
  m.def("wrap_angle", &WrapAngle, "a"_a, "The angle a wrapped into (-pi, pi] (sim/angles.h, the C++ side's own).");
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
}

}  // namespace snakesim::py_module

PYBIND11_MODULE(_snakesim, m) {
  using namespace snakesim;
  using namespace snakesim::py_module;
  m.doc() =
      "snakesim's engine (C++): scenarios, Simulation, run, sweep, atlas, tune. Import `snakesim`, not this.";
  // Bad input (a scenario key, a value, a file): the file reader's message, as a ValueError.
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  BindScenarioFunctions(m);
  BindBatch(m);
  BindTune(m);
  BindSimulation(m);
}
