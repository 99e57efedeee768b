#pragma once
// What `snakesim tune` writes after its tuning (batch/tune.h), as text: tune.json (the best parameters, the
// tuned scenario document, the protocol, the evaluation) and tune.md (the protocol, the convergence plot's
// place, the parameters beside the scenario's own, and the evaluation tables on the evaluation seeds only:
// the scenario's gains and the tuned ones on the same runs). The plot is drawn by the command
// (app/tune_output.h) from the history.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/tune.h"

namespace snakesim {

struct TuneReportMeta {
  std::string command;        // the command line, without --out, --jobs and --resume
  std::string scenario_file;  // as given
  double wall_seconds = 0.;   // the tuning's (this process's evaluations)
  double eval_wall_seconds = 0.;
  std::string figure;  // "fig/convergence.png" ("" when not drawn)
};

nlohmann::json TuneJson(const TuneOptions& o, const std::vector<TuneRun>& runs,
                        const nlohmann::json& tuned_doc, const TuneEvaluation& e, const TuneReportMeta& m);
std::string TuneMarkdown(const TuneOptions& o, const std::vector<TuneRun>& runs, const TuneEvaluation& e,
                         const TuneReportMeta& m);
// Its two halves: the protocol, parameters and convergence; the evaluation tables (what `snakesim merge` of
// the evaluation's shards writes from the merged runs).
std::string TuneMarkdownHead(const TuneOptions& o, const std::vector<TuneRun>& runs, const TuneReportMeta& m);
std::string TuneEvaluationMarkdown(const std::vector<unsigned>& eval_seeds, const std::string& objective,
                                   const TuneEvaluation& e);
nlohmann::json TuneEvaluationJson(const std::vector<unsigned>& eval_seeds, const TuneEvaluation& e);
// What ScoreTuneRows reads of a problem (objective, constraints, penalty, …), for a shard's shard.json.
nlohmann::json TuneScoringJson(const TuneProblem& p);
TuneProblem TuneScoringFromJson(const nlohmann::json& j);

}  // namespace snakesim
