#include "json_py.h"

#include <fstream>
#include <string>

#include "io/input_error.h"

namespace snakesim::pyapi {

namespace py = pybind11;

py::object LoadScenarioDict(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open scenario file");
  try {
    return JsonToPython(nlohmann::ordered_json::parse(in, nullptr, true, /*ignore_comments=*/true));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
}

namespace {
std::string Child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
}  // namespace

nlohmann::json PythonToJson(const py::handle& o, const std::string& path) {
  if (o.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(o)) return o.cast<bool>();  // before int: Python's bool is an int
  if (py::isinstance<py::int_>(o)) return o.cast<long long>();
  if (py::isinstance<py::float_>(o)) return o.cast<double>();
  if (py::isinstance<py::str>(o)) return o.cast<std::string>();
  if (py::isinstance<py::dict>(o)) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [k, v] : o.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw py::type_error("scenario key " + std::string(py::repr(k)) +
                             (path.empty() ? "" : " in '" + path + "'") + ": keys must be strings");
      const std::string key = k.cast<std::string>();
      j[key] = PythonToJson(v, Child(path, key));
    }
    return j;
  }
  if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) {
    nlohmann::json j = nlohmann::json::array();
    std::size_t i = 0;
    for (const py::handle& v : o) j.push_back(PythonToJson(v, Child(path, std::to_string(i++))));
    return j;
  }
  // numpy arrays and scalars: through their Python equivalents.
  if (py::hasattr(o, "tolist") && py::hasattr(o, "dtype")) return PythonToJson(o.attr("tolist")(), path);
  throw py::type_error("scenario key '" + path + "': a value of type " +
                       std::string(py::str(py::type::handle_of(o).attr("__name__"))) +
                       " is not a JSON value (use dict, list, str, int, float, bool or None)");
}

}  // namespace snakesim::pyapi
