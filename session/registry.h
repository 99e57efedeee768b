#pragma once
// The scenario registry as the UI offers it: every registered scenario's reference as a scripted source.
#include <string>
#include <vector>

#include "session/session.h"

namespace snakesim {

// The references of the registered scenarios (those that load), labelled by registry name. A Session leaves
// out the one from its current scenario's file.
std::vector<ScriptedSource> RegisteredReferences();

}  // namespace snakesim
