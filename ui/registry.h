#pragma once
// The scenario registry as the UI offers it: every registered scenario's reference as a scripted source.
#include <string>
#include <vector>

#include "ui/session.h"

namespace snakesim::ui {

// The references of the registered scenarios (those that load), labelled by name, except `exclude`.
std::vector<ScriptedSource> RegisteredReferences(const std::string& exclude);

}  // namespace snakesim::ui
