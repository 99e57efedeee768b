#pragma once
// A scenario's JSON document as Python objects and back: the dict that snakesim.load_scenario returns and
// Simulation(dict) takes. JSON objects are dicts (key order kept), arrays lists, numbers int or float,
// true/false bool, null None. From Python, tuples and numpy arrays read as arrays and numpy scalars as
// numbers; anything else raises TypeError naming the key path, so that the file reader (ParseScenario)
// sees only what a file could hold and gives its own messages for keys and values.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

namespace snakesim::pyapi {

// For nlohmann::json and nlohmann::ordered_json (the latter keeps a file's key order).
template <class Json>
pybind11::object JsonToPython(const Json& j) {
  namespace py = pybind11;
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = JsonToPython(v);
      return std::move(d);
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(JsonToPython(v));
      return std::move(l);
    }
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.template get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.template get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.template get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.template get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.template get<std::string>());
    default:
      return py::none();
  }
}
// A scenario file's document in its key order (comments allowed, as LoadScenarioJson).
pybind11::object LoadScenarioDict(const std::string& path);
// path: the key path so far, for messages ("robot.n", "failures.0.joint").
nlohmann::json PythonToJson(const pybind11::handle& o, const std::string& path = "");

}  // namespace snakesim::pyapi
