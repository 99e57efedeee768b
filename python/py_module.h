#pragma once
// The parts the C++ half of the Python module `snakesim` shares between its files: a scenario given from
// Python, numpy copies, and the functions that add each group of bindings to the module
// (snakesim_py.cpp: the module and the scenario functions; py_batch.cpp: run, sweep, atlas, tune, objective;
// py_simulation_bind.cpp: the Simulation class).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "sim/state.h"

namespace snakesim::py_module {

namespace py = pybind11;

// A scenario given as a name or path (str, os.PathLike) or as its JSON document (dict): the document, the
// name that messages and metrics.json's "source" give it, and the document as Python objects in the file's
// order.
struct ScenarioInput {
  nlohmann::json doc;
  std::string source;
  py::object dict;
};

std::string FsPath(const py::object& p);
ScenarioInput ScenarioFromPython(const py::object& scenario, const std::optional<std::string>& source);
py::object JsonText(const std::string& text);
py::array_t<double> Array(const Eigen::VectorXd& v);
py::array_t<double> Eta(const State& x);

void BindScenarioFunctions(py::module_& m);
void BindBatch(py::module_& m);
void BindTune(py::module_& m);
void BindSimulation(py::module_& m);

}  // namespace snakesim::py_module
