#pragma once
// What `snakesim tune` writes after its tuning: DIR/tuned.json (the tuned scenario, a file `snakesim run`
// takes), DIR/tune.json, DIR/tune.md with its convergence plot DIR/fig/convergence.png (cairo,
// figure/cairo_figure.h), and the evaluation runs DIR/eval_scenario.csv and DIR/eval_tuned.csv (atlas.csv's
// columns, batch/atlas.h).
#include <string>
#include <vector>

#include "batch/shard.h"
#include "batch/tune.h"
#include "batch/tune_report.h"

namespace snakesim::app {

// The objective and the best so far of every evaluation, one panel per tuning.
void WriteConvergencePlot(const std::vector<TuneRun>& runs, const std::string& objective,
                          const std::string& path);

// --shard I/N of a finished tuning's evaluation: the shard's runs of the evaluation set (the scenario's and
// the tuned gains on the evaluation seeds, in that order) into DIR/eval.csv (a `gains` column, then
// atlas.csv's), and DIR/shard.json with what MergeTune needs: the report's first half, tune.json without the
// evaluation, the objective's scoring and the convergence. Returns the exit code.
int WriteTuneEvaluationShard(const std::string& out, const TuneOptions& o, const std::vector<TuneRun>& runs,
                             const nlohmann::json& tuned_doc, const ShardSpec& shard, TuneReportMeta meta);
// `snakesim merge` of those shards: the evaluation's rows back in order, then every file `tune` writes.
int MergeTune(const MergedShards& m, const std::string& out);

// Writes every file; returns tune.md's text.
std::string WriteTuneOutputs(const std::string& out, const TuneOptions& o, const std::vector<TuneRun>& runs,
                             const nlohmann::json& tuned_doc, const TuneEvaluation& e, TuneReportMeta meta);

}  // namespace snakesim::app
