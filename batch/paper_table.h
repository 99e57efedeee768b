#pragma once
// The table of measured metrics beside the paper's (each scenario file's "paper" object), as Markdown and
// CSV:
//   snakesim table [SCENARIO…] --plants box2d,model --out DIR
// One row per (scenario, plant); a cell reads "measured (paper)" where the paper reports the figure.
#include <string>
#include <vector>

#include "sim/metrics.h"
#include "sim/scenario.h"

namespace snakesim {

struct TableRow {
  Scenario scenario;  // as run (name, plant, paper figures)
  Metrics metrics;
  double wall_seconds = 0.;
};

// The metrics the table shows, in order.
const std::vector<std::string>& TableMetrics();

std::string TableMarkdown(const std::vector<TableRow>& rows);
std::string TableCsv(const std::vector<TableRow>& rows);  // measured and paper_* columns

}  // namespace snakesim
