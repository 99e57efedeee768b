#pragma once
// One objective evaluation of `snakesim tune` (batch/tune.h): the scenario document with the parameters'
// values written in, run over its failure set (batch/failure_set.h, the atlas's: the healthy baseline and
// every case) once per seed, in parallel, as an atlas (batch/atlas.h; recovered marked by
// batch/recovery.h); without a failure set the scenario alone (its own failures, if any) once per seed.
// The objective J, minimised:
//   a metric M (any of MetricNames(), e.g. mean_err_pos_after_failure):  J = mean over the failure runs (all
//     runs without a failure set) of M, a diverged run counting P (--divergence-penalty, default 10);
//   recovered:       J = −(recovered cells / cells)   (a cell over the seeds given, batch/recovery.h);
//   recovery_ratio:  J = mean over the failure runs of min(r, P), r the run's recovery ratio;
// plus, for each constraint M_k ≤ c_k (--max M=c): P · max(0, max_runs M_k / c_k − 1) (over every run, the
// baselines included); M is a metric, or a per-step quantity whose maximum is one (tau_norm: max_tau_norm);
// healthy_M: over the healthy runs only (`--max healthy_mean_err_pos=0.083` keeps the healthy baseline within
// 10 % of 0.0754 m while the failures are tuned for). The penalties keep J finite and ordered for every optimiser of NLopt (the local ones
// take no constraints).
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "batch/atlas.h"
#include "batch/failure_set.h"

namespace snakesim {

struct TuneProblem {
  nlohmann::json doc;  // the scenario document, command-line overrides applied
  std::string file;
  bool has_failure_set = false;  // --joints, --times or --modes given
  FailureSetOptions failures;
  std::string objective = "mean_err_pos_after_failure";
  std::vector<std::pair<std::string, double>> maxima;  // --max NAME=V
  double recovered_within = kDefaultRecoveredWithin;
  double divergence_penalty = 10.;
  int jobs = 0;  // threads per evaluation (0: all cores)
  // Sees every scenario an evaluation runs, before it runs (tests check the seeds of the protocol).
  std::function<void(const Scenario&)> observe;
};

struct TuneScore {
  double objective = 0.;   // J, penalties included
  double penalty = 0.;     // the constraints' part of J
  double mean_after = 0.;  // mean over the failure runs of mean_err_pos_after_failure (NaN: none finite)
  double healthy = 0.;     // mean over the healthy runs of mean_err_pos (NaN: none)
  int recovered_cells = 0, cells = 0, diverged = 0, runs = 0;
  std::vector<double> maxima;  // max over the runs of each constraint's metric
};

// Checks the objective's and the constraints' names (InputError with "did you mean") and the numbers.
void CheckTuneProblem(const TuneProblem& p);

// The problem's runs of the document `doc` (the parameters' values written in) for these seeds, as an atlas
// plan (the scenario alone: one healthy-looking case per seed, its own failures kept).
AtlasPlan MakeTuneSetPlan(const TuneProblem& p, const nlohmann::json& doc, const std::vector<unsigned>& seeds);
// Runs them (every scenario shown to p.observe first).
std::vector<AtlasRow> RunTuneSet(const TuneProblem& p, const nlohmann::json& doc,
                                 const std::vector<unsigned>& seeds);
TuneScore ScoreTuneRows(const TuneProblem& p, const std::vector<AtlasRow>& rows);

// Per cell (joints, time, mode) of the failure rows: recovered runs and seeds, in the rows' order.
struct TuneCell {
  FailureCase c;
  int recovered = 0, seeds = 0, diverged = 0;
  double mean_after = 0.;  // mean over the seeds of mean_err_pos_after_failure (NaN if any is)
};
std::vector<TuneCell> TuneCells(const std::vector<AtlasRow>& rows);

}  // namespace snakesim
