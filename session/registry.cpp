#include "session/registry.h"

#include "io/scenario_file.h"

namespace snakesim {

std::vector<ScriptedSource> RegisteredReferences() {
  std::vector<ScriptedSource> out;
  for (const std::string& name : ListScenarios()) {
    try {
      out.push_back({"reference of " + name, LoadScenario(ResolveScenarioPath(name))});
    } catch (const std::exception&) {
      // A scenario that does not load is reported where it is run, not here.
    }
  }
  return out;
}

}  // namespace snakesim
