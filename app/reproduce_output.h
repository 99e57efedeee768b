#pragma once
// What `snakesim reproduce` writes after its runs (the figures, drawn headless, table.csv, sweep.csv,
// summary.md, report.md), shared with `snakesim merge` of reproduce shards (--shard I/N, batch/shard.h),
// which rebuilds the plan and the results from the shards and writes the same files.
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/report_template.h"
#include "batch/reproduce_plan.h"
#include "figure/cairo_figure.h"

namespace snakesim::app {

// Draws the figures into DIR/fig/ and writes the files; prints the summary. 0, or 1 when the figures could
// not be drawn.
int WriteReproduceOutputs(ReproduceData& d, const ReproducePlan& plan, const std::string& out,
                          const ReportTemplate& report, std::chrono::steady_clock::time_point t0,
                          figure::FigureFormat figure_format);
// shard.json's meta of a reproduce shard: quick, the figure format, the report's parallel-run count, the
// options after --out.
nlohmann::json ReproduceShardMeta(const ReproducePlan& plan, bool quick, int jobs, const std::string& rest,
                                  const std::string& figure_format);
// The run list's identity for shards (every run's directory, scenario, trace options, duration).
std::vector<std::string> ReproduceRunKeys(const ReproducePlan& plan);

}  // namespace snakesim::app
