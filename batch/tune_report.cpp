#include "batch/tune_report.h"

#include <fmt/format.h>

#include <cmath>

#include "io/input_error.h"

namespace snakesim {

namespace {

std::string Num(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "–"; }

template <class V>
std::string Join(const V& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + fmt::format("{}", x);
  return s;
}

nlohmann::json ScoreJson(const TuneScore& s) {
  return {{"objective", s.objective},
          {"penalty", s.penalty},
          {"mean_err_pos_after_failure", s.mean_after},
          {"healthy_mean_err_pos", s.healthy},
          {"recovered_cells", s.recovered_cells},
          {"cells", s.cells},
          {"diverged", s.diverged},
          {"runs", s.runs}};
}

nlohmann::json ProtocolJson(const TuneOptions& o) {
  const TuneProblem& p = o.problem;
  nlohmann::json params = nlohmann::json::array();
  for (const TuneParam& q : o.params)
    params.push_back({{"key", q.key}, {"range", {q.lo, q.hi}}, {"log", q.log}, {"tie", q.tie}});
  nlohmann::json maxima = nlohmann::json::object();
  for (const auto& [name, limit] : p.maxima) maxima[name] = limit;
  nlohmann::json failures = nullptr;
  if (p.has_failure_set)
    failures = {{"joints", p.failures.joints}, {"times", p.failures.times}, {"modes", p.failures.modes}};
  return {{"params", params},
          {"failure_set", failures},
          {"objective", p.objective},
          {"max", maxima},
          {"tune_seeds", o.tune_seeds},
          {"eval_seeds", o.eval_seeds},
          {"optimizer", o.optimizer},
          {"budget", o.budget},
          {"per_joint", o.per_joint},
          {"recovered_within", p.recovered_within},
          {"divergence_penalty", p.divergence_penalty},
          {"nlopt_seed", o.rng_seed},
          {"initial_step", o.initial_step}};
}

// One table row per parameter: the scenario's value and each tuning's best.
void ParamTable(std::string& md, const TuneOptions& o, const std::vector<TuneRun>& runs) {
  md += "| parameter | range | scenario's (start) |";
  for (const TuneRun& r : runs) md += fmt::format(" tuned{} |", r.label.empty() ? "" : " (" + r.label + ")");
  md += "\n|---|---|---|";
  for (size_t i = 0; i < runs.size(); ++i) md += "---|";
  md += "\n";
  for (size_t k = 0; k < o.params.size(); ++k) {
    const TuneParam& p = o.params[k];
    md += fmt::format("| `{}`{} | [{}, {}]{} | {} |", p.key, p.tie ? " (tied)" : "", p.lo, p.hi,
                      p.log ? " log" : "", Num(runs.at(0).start[k]));
    for (const TuneRun& r : runs) md += fmt::format(" {} |", Num(r.best[k]));
    md += "\n";
  }
  md +=
      "\n| tuning | evaluations | resumed from the history | best (evaluation) | start's objective | stop |\n"
      "|---|---|---|---|---|---|\n";
  for (const TuneRun& r : runs)
    md += fmt::format("| {} | {} | {} | {} (#{}) | {} | {} |\n", r.label.empty() ? "one gain set" : r.label,
                      r.history.size(), r.resumed, Num(r.best_objective), r.best_index,
                      Num(r.history.front().score.objective), r.stop);
  md += "\n";
}

void EvaluationTables(std::string& md, const std::vector<unsigned>& eval_seeds, const std::string& objective,
                      const TuneEvaluation& e) {
  if (eval_seeds.empty()) {
    md +=
        "## Evaluation\n\nNo evaluation seeds (--eval-seeds): the tuned gains were not evaluated on unseen "
        "seeds; the numbers above are on the tuning seeds and say nothing about generalisation.\n";
    return;
  }
  md += fmt::format(
      "## Evaluation on the evaluation seeds {} (never seen by the optimiser)\n\nThe scenario's gains and "
      "the "
      "tuned ones on the same runs ({} each).\n\n| gains | objective ({}) | healthy mean_err_pos [m] | "
      "mean_err_pos_after_failure [m] | recovered cells | diverged runs |\n|---|---|---|---|---|---|\n",
      Join(eval_seeds), e.start.runs, objective);
  for (const auto& [label, s] :
       {std::pair<const char*, const TuneScore&>{"scenario's", e.start}, {"tuned", e.tuned}})
    md += fmt::format("| {} | {} | {} | {} | {}/{} | {} |\n", label, Num(s.objective), Num(s.healthy),
                      Num(s.mean_after), s.recovered_cells, s.cells, s.diverged);
  if (std::isfinite(e.start.healthy) && e.start.healthy > 0.)
    md += fmt::format("\nHealthy baseline: the tuned gains' mean_err_pos is {:+.1f} % of the scenario's.\n",
                      100. * (e.tuned.healthy / e.start.healthy - 1.));
  const std::vector<TuneCell> a = TuneCells(e.start_rows), b = TuneCells(e.tuned_rows);
  if (a.empty()) return;
  md +=
      "\n### Per cell\n\nmean_err_pos_after_failure [m], mean over the evaluation seeds (recovered runs / "
      "seeds; R: the cell is recovered)\n\n| joints | time [s] | mode | scenario's | tuned "
      "|\n|---|---|---|---|---|\n";
  for (size_t k = 0; k < a.size() && k < b.size(); ++k)
    md += fmt::format("| {} | {} | {} | {} ({}/{}){} | {} ({}/{}){} |\n", FailureJointsText(a[k].c),
                      a[k].c.time, a[k].c.mode, Num(a[k].mean_after), a[k].recovered, a[k].seeds,
                      CellRecovers(a[k].recovered, a[k].seeds) ? " R" : "", Num(b[k].mean_after),
                      b[k].recovered, b[k].seeds, CellRecovers(b[k].recovered, b[k].seeds) ? " R" : "");
}

}  // namespace

nlohmann::json TuneJson(const TuneOptions& o, const std::vector<TuneRun>& runs,
                        const nlohmann::json& tuned_doc, const TuneEvaluation& e, const TuneReportMeta& m) {
  nlohmann::json tunings = nlohmann::json::array();
  for (const TuneRun& r : runs) {
    nlohmann::json best = nlohmann::json::object(), start = nlohmann::json::object();
    for (size_t k = 0; k < o.params.size(); ++k)
      best[o.params[k].key] = r.best[k], start[o.params[k].key] = r.start[k];
    tunings.push_back({{"label", r.label},
                       {"joints", r.joints},
                       {"history", r.history_file},
                       {"evaluations", r.history.size()},
                       {"resumed", r.resumed},
                       {"best", best},
                       {"start", start},
                       {"best_objective", r.best_objective},
                       {"best_evaluation", r.best_index},
                       {"start_objective", r.history.front().score.objective},
                       {"stop", r.stop}});
  }
  nlohmann::json j = {{"command", m.command},           {"scenario_file", m.scenario_file},
                      {"protocol", ProtocolJson(o)},    {"tunings", tunings},
                      {"tuned_scenario", "tuned.json"}, {"scenario", tuned_doc},
                      {"wall_seconds", m.wall_seconds}, {"eval_wall_seconds", m.eval_wall_seconds}};
  if (!runs.empty() && runs.size() == 1) j["best"] = tunings[0]["best"];
  if (!o.eval_seeds.empty())
    j["evaluation"] = {
        {"seeds", o.eval_seeds}, {"scenario", ScoreJson(e.start)}, {"tuned", ScoreJson(e.tuned)}};
  return j;
}

nlohmann::json TuneEvaluationJson(const std::vector<unsigned>& eval_seeds, const TuneEvaluation& e) {
  return {{"seeds", eval_seeds}, {"scenario", ScoreJson(e.start)}, {"tuned", ScoreJson(e.tuned)}};
}

std::string TuneEvaluationMarkdown(const std::vector<unsigned>& eval_seeds, const std::string& objective,
                                   const TuneEvaluation& e) {
  std::string md;
  EvaluationTables(md, eval_seeds, objective, e);
  return md;
}

nlohmann::json TuneScoringJson(const TuneProblem& p) {
  nlohmann::json maxima = nlohmann::json::array();
  for (const auto& [name, limit] : p.maxima) maxima.push_back({name, limit});
  return {{"file", p.file},
          {"has_failure_set", p.has_failure_set},
          {"objective", p.objective},
          {"maxima", maxima},
          {"recovered_within", p.recovered_within},
          {"divergence_penalty", p.divergence_penalty}};
}

TuneProblem TuneScoringFromJson(const nlohmann::json& j) {
  TuneProblem p;
  try {
    p.file = j.at("file").get<std::string>();
    p.has_failure_set = j.at("has_failure_set").get<bool>();
    p.objective = j.at("objective").get<std::string>();
    for (const nlohmann::json& m : j.at("maxima"))
      p.maxima.emplace_back(m.at(0).get<std::string>(), m.at(1).get<double>());
    p.recovered_within = j.at("recovered_within").get<double>();
    p.divergence_penalty = j.at("divergence_penalty").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("shard.json: bad tune scoring (") + e.what() + ")");
  }
  return p;
}

std::string TuneMarkdown(const TuneOptions& o, const std::vector<TuneRun>& runs, const TuneEvaluation& e,
                         const TuneReportMeta& m) {
  return TuneMarkdownHead(o, runs, m) + TuneEvaluationMarkdown(o.eval_seeds, o.problem.objective, e);
}

std::string TuneMarkdownHead(const TuneOptions& o, const std::vector<TuneRun>& runs,
                             const TuneReportMeta& m) {
  const TuneProblem& p = o.problem;
  std::string md = fmt::format("# Tuning: {}\n\n`{}`\n\n", m.scenario_file, m.command);
  std::string set = "the scenario alone (its own failures)";
  if (p.has_failure_set)
    set = fmt::format("joints {}, failure times {} s, mode(s) {} (and the healthy baseline)",
                      p.failures.joints.empty() ? std::string("all") : Join(p.failures.joints),
                      Join(p.failures.times), Join(p.failures.modes));
  std::string maxima;
  for (const auto& [name, limit] : p.maxima)
    maxima += fmt::format("{}{} ≤ {}", maxima.empty() ? "" : ", ", name, limit);
  md += fmt::format(
      "Optimiser `{}` (NLopt), budget {} evaluation(s){}, objective `{}` (minimised; a diverged run counts "
      "{}){}, "
      "over {} on the tuning seeds {}. Recovered: mean e_pos after the failure ≤ {} × the same seed's "
      "healthy "
      "run's, a cell when ≥ 70 % of its seeds. Wall time {:.0f} s for the tuning, {:.0f} s for the "
      "evaluation. "
      "Every evaluation is in the history file(s); the tuned scenario is [tuned.json](tuned.json) (`snakesim "
      "run "
      "tuned.json`).\n\n",
      o.optimizer, o.budget, o.per_joint ? " per joint" : "", p.objective, p.divergence_penalty,
      maxima.empty() ? "" : ", constraints " + maxima + " (as penalties)", set, Join(o.tune_seeds),
      p.recovered_within, m.wall_seconds, m.eval_wall_seconds);
  md += "## Parameters\n\n";
  ParamTable(md, o, runs);
  if (!m.figure.empty()) md += fmt::format("## Convergence\n\n![objective per evaluation]({})\n\n", m.figure);
  return md;
}

}  // namespace snakesim
