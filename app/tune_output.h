#pragma once
// What `snakesim tune` writes after its tuning: DIR/tuned.json (the tuned scenario, a file `snakesim run`
// takes), DIR/tune.json, DIR/tune.md with its convergence plot DIR/fig/convergence.png (cairo,
// figure/cairo_figure.h), and the evaluation runs DIR/eval_scenario.csv and DIR/eval_tuned.csv (atlas.csv's
// columns, batch/atlas.h).
#include <string>
#include <vector>

#include "batch/tune.h"
#include "batch/tune_report.h"

namespace snakesim::app {

// The objective and the best so far of every evaluation, one panel per tuning.
void WriteConvergencePlot(const std::vector<TuneRun>& runs, const std::string& objective,
                          const std::string& path);

// Writes every file; returns tune.md's text.
std::string WriteTuneOutputs(const std::string& out, const TuneOptions& o, const std::vector<TuneRun>& runs,
                             const nlohmann::json& tuned_doc, const TuneEvaluation& e, TuneReportMeta meta);

}  // namespace snakesim::app
