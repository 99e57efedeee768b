#include "io/scenario_load.h"

#include <iostream>
#include <iterator>

#include "io/assets.h"
#include "io/input_error.h"
#include "io/scenario_edit.h"
#include "io/scenario_file.h"

namespace snakesim {

void ScenarioOverrides::add_sets(const std::vector<std::string>& texts) {
  for (const std::string& t : texts) sets.push_back(ParseAssignment(t));
}

ScenarioDocument LoadScenarioDocument(const std::string& name_or_path) {
  ScenarioDocument d;
  if (name_or_path == "-") {
    d.file = "<stdin>";
    const std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
      throw InputError("<stdin>: no scenario JSON on standard input");
    d.doc = ParseScenarioJsonText(text, d.file);
    return d;
  }
  d.file = ResolveScenarioPath(name_or_path);
  d.doc = LoadScenarioJson(d.file);
  return d;
}

void ApplyOverrides(nlohmann::json& doc, const std::string& file, const ScenarioOverrides& o) {
  for (const auto& [key, value] : o.sets) SetValueAtPath(doc, key, value, file);
  if (o.plant) SetValueAtPath(doc, "plant.type", *o.plant, file);
  if (o.duration) SetNumberAtPath(doc, "duration", *o.duration, file);
}

Scenario ParseValidScenario(const nlohmann::json& doc, const std::string& file, bool overridden) {
  Scenario s = ParseScenario(doc, file);
  if (const std::string err = ValidateScenario(s); !err.empty())
    throw InputError(file + (overridden ? " (with command-line overrides)" : "") + ": " + err);
  return s;
}

Scenario OverrideAndParse(ScenarioDocument& d, const ScenarioOverrides& o) {
  ApplyOverrides(d.doc, d.file, o);
  return ParseValidScenario(d.doc, d.file, !o.empty());
}

}  // namespace snakesim
