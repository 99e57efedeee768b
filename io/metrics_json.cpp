#include "io/metrics_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "io/version.h"

namespace snakesim {

std::string MetricsJson(const Metrics& m, const Scenario& s) {
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["source"] = s.source;
  j["plant"] = ToString(s.plant.type);
  j["n"] = s.robot.n;
  j["estimator"] = ToString(s.estimator);
  j["seed"] = s.seed;
  j["snakesim_version"] = SnakesimVersion();
  for (const auto& [k, v] : m.values) {
    if (std::isfinite(v))
      j[k] = v;
    else
      j[k] = nullptr;
  }
  j["failed_joints"] = m.failed_joints;
  j["diverged"] = m.diverged;
  if (m.diverged) j["divergence"] = m.divergence;
  return j.dump(2) + "\n";
}

}  // namespace snakesim
