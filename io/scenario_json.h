#pragma once
// A Scenario written back as a scenario document (the keys of docs/scenarios.md), for what a run used when
// no file says it exactly: the app's session after edits in its panels, exported as trace.h5's "scenario"
// attribute. ParseScenario(ScenarioToJson(s)) gives s again (tests/test_scenario_json.cpp); values that
// mean "derived" (NaN origin, heading, L, b; an infinite failure end) are left out, as a file would.
#include <nlohmann/json.hpp>

#include "sim/scenario.h"

namespace snakesim {

nlohmann::json ScenarioToJson(const Scenario& s);

}  // namespace snakesim
