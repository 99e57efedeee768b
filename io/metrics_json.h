#pragma once
// metrics.json (docs/file-formats.md "metrics.json"): the scenario's identity (name, source, plant, n,
// estimator, seed), the program's version (`snakesim_version`, io/version.h), then every metric of
// MetricNames() (NaN as null), then failed_joints, diverged and the divergence message.
#include <string>

#include "sim/metrics.h"
#include "sim/scenario.h"

namespace snakesim {

std::string MetricsJson(const Metrics& m, const Scenario& s);

}  // namespace snakesim
