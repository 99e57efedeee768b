#include "io/scenario_edit.h"

#include <fmt/format.h>

#include <cmath>

#include "io/json_reader.h"

namespace snakesim {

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

}  // namespace snakesim
