#pragma once
// `snakesim tune SCENARIO`: numeric scenario keys (gains, batch/tune_params.h) searched by an NLopt optimiser
// to minimise an objective over a failure set (batch/tune_objective.h), with a fair protocol:
//   - the optimiser sees only the tuning seeds (--tune-seeds); the evaluation seeds (--eval-seeds), which
//     must not overlap them, run only after it has finished, for the scenario's own values (the paper's
//     gains) and the tuned ones on the same runs (TuneEvaluation);
//   - every evaluation is appended to DIR/history.csv as it completes (one line, flushed): an interrupted
//     tuning (SIGINT, a killed job) resumes from it (--resume DIR) bit for bit, the optimiser replaying the
//     recorded objective values (NLopt is deterministic for given values; its random numbers are seeded);
//   - --per-joint: one tuning per joint of the failure set (that joint's cells only), each with its own
//     history (DIR/joint_J/history.csv), giving the gain schedule controller.schedule
//     [{"failed": [J], "gains": {…}}] (sim/gain_schedule.h).
// Optimisers (--optimizer): local bobyqa (LN_BOBYQA), cobyla (LN_COBYLA), neldermead (LN_NELDERMEAD), sbplx
// (LN_SBPLX); global crs2 (GN_CRS2_LM), isres (GN_ISRES), esch (GN_ESCH). Each works on u ∈ [0, 1]^d and
// starts at the scenario's values; the budget is NLopt's maxeval.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/tune_objective.h"
#include "batch/tune_params.h"

namespace snakesim {

struct TuneOptions {
  std::vector<TuneParam> params;
  TuneProblem problem;
  std::vector<unsigned> tune_seeds;  // empty: the scenario's seed
  std::vector<unsigned> eval_seeds;  // disjoint from tune_seeds; empty: no evaluation
  std::string optimizer = "bobyqa";
  int budget = 50;  // evaluations (per joint with per_joint)
  bool per_joint = false;
  unsigned rng_seed = 1;      // NLopt's random numbers
  double initial_step = 0.1;  // the local optimisers' first step in u ∈ [0, 1] (BOBYQA's ρ_begin)
  bool replay_only = false;   // the history must hold every evaluation (a shard of the evaluation)
  // Called after each evaluation (a new one or one read back from the history), from the optimiser's thread.
  std::function<void(int eval, int budget, double objective, double best)> progress;
};

// The optimisers' names, in --optimizer's order.
const std::vector<std::string>& TuneOptimizerNames();
// Checks everything that can be checked before a run: names, ranges, seeds (overlap), budget; InputError.
void CheckTuneOptions(const TuneOptions& o);

struct TuneEval {
  int index = 0;               // 1-based
  std::vector<double> u;       // the optimiser's point
  std::vector<double> values;  // the parameters' values
  TuneScore score;
  std::string line;  // the history.csv line (without the newline)
};

struct TuneRun {
  std::string label;        // "" (one tuning) or "joint J" (per joint)
  std::vector<int> joints;  // the failure set's joints of this tuning
  std::vector<double> start, best;
  int best_index = 0;  // 1-based evaluation of the best
  double best_objective = 0.;
  std::vector<TuneEval> history;
  int resumed = 0;           // evaluations read back from the history file
  std::string stop;          // NLopt's reason
  std::string history_file;  // relative to the output directory
};

// The tuning(s) into out_dir (history files; nothing else). resume: read the history files there first.
std::vector<TuneRun> RunTuning(const TuneOptions& o, const std::string& out_dir, bool resume);

// The scenario document with a tuning's results: one run's values, or the per-joint schedule.
nlohmann::json TunedDocument(const TuneOptions& o, const std::vector<TuneRun>& runs);

// The evaluation on o.eval_seeds: the scenario as given and the tuned one, on the same runs.
struct TuneEvaluation {
  std::vector<AtlasRow> start_rows, tuned_rows;
  TuneScore start, tuned;
};
TuneEvaluation EvaluateTuning(const TuneOptions& o, const nlohmann::json& tuned_doc);

// history.csv's header for these parameters and constraints.
std::string TuneHistoryHeader(const TuneOptions& o);

}  // namespace snakesim
