#pragma once
// The asset registry: where assets/ is, and scenario names. A name ("default", "paper/case1_right_turn")
// or a path resolves to a scenario file under assets/scenarios/ (NAME, NAME.json or paper/NAME.json).
#include <string>
#include <vector>

namespace snakesim {

// The directory holding assets/ (compiled-in source dir, or next to the executable), and the scenario
// registry: a name ("default", "paper/case1_right_turn") or a path resolves to a file.
std::string AssetsDir();
std::string ResolveScenarioPath(const std::string& name_or_path);
std::vector<std::string> ListScenarios();  // registry names, sorted

}  // namespace snakesim
