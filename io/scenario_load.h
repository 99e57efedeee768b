#pragma once
// Load, override, parse: the one way every front end (`run`, `sweep`, `table`, `atlas`, `tune`, Python's run,
// sweep, atlas, tune and objective) turns a scenario name and its command-line overrides into a Scenario.
// The overrides edit the scenario's JSON document, never the parsed struct, so every value gets the file
// reader's checks and messages, and the document that ran (trace.h5's "scenario", tune.json) has them:
//   --set KEY=VALUE  →  doc[KEY] = VALUE (io/scenario_edit.h: a JSON value or a string)
//   --plant P        →  doc["plant"]["type"] = P
//   --duration S     →  doc["duration"] = S
// applied in that order; then ParseScenario and ValidateScenario.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/scenario.h"

namespace snakesim {

struct ScenarioOverrides {
  std::vector<std::pair<std::string, nlohmann::json>> sets;  // --set, in order
  std::optional<std::string> plant;                          // --plant (plant.type)
  std::optional<double> duration;                            // --duration [s]

  // Adds --set texts "KEY=VALUE" (ParseAssignment); throws InputError without '='.
  void add_sets(const std::vector<std::string>& texts);
  bool empty() const { return sets.empty() && !plant && !duration; }
};

// A scenario document and the file it came from ("<stdin>" or "<dict>" when it is not a file).
struct ScenarioDocument {
  std::string file;
  nlohmann::json doc;
};

// The document of a scenario file or registered name (ResolveScenarioPath, LoadScenarioJson); "-" reads
// standard input.
ScenarioDocument LoadScenarioDocument(const std::string& name_or_path);
// Edits doc with the overrides (throws InputError naming `file` and the key for a bad path or type).
void ApplyOverrides(nlohmann::json& doc, const std::string& file, const ScenarioOverrides& o);
// ParseScenario, then ValidateScenario: InputError "FILE: …" or, with overrides, "FILE (with command-line
// overrides): …" for the latter.
Scenario ParseValidScenario(const nlohmann::json& doc, const std::string& file, bool overridden = true);
// All three: the document edited in place, and its Scenario.
Scenario OverrideAndParse(ScenarioDocument& d, const ScenarioOverrides& o);

}  // namespace snakesim
