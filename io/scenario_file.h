#pragma once
// Scenario files (JSON, under assets/scenarios/): the one parser every executable uses.
// The keys and their defaults are documented in docs/scenarios.md; an unknown key or a bad value throws
// InputError naming the file, the key path, the value and what is allowed.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/assets.h"
#include "io/json_reader.h"
#include "sim/scenario.h"

namespace snakesim {

Scenario ParseScenario(const nlohmann::json& j, const std::string& file);
Scenario LoadScenario(const std::string& path);
// The JSON document of a scenario file (comments allowed), unparsed: for tools that edit it (sweeps).
nlohmann::json LoadScenarioJson(const std::string& path);
// The same from text (`snakesim run -` reads standard input); `file` names it in messages.
nlohmann::json ParseScenarioJsonText(const std::string& text, const std::string& file);

}  // namespace snakesim
