// `snakesim tune SCENARIO --param KEY --range A:B [--log] [--tie] … [--joints LIST] [--times LIST]
// [--modes LIST] [--tune-seeds LIST] [--eval-seeds LIST] [--objective NAME] [--max NAME=V …]
// [--optimizer NAME] [--budget N] [--per-joint] [--recovered-within X] [--resume DIR] [--out DIR] [--jobs
// N]`: batch/tune.h's tuning, then the evaluation on the evaluation seeds; writes DIR/history.csv as it goes
// and DIR/tune.json, tune.md, tuned.json at the end (app/tune_output.h).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/tune_output.h"
#include "batch/shard.h"
#include "batch/tune.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/scenario_load.h"
#include "sim/failures.h"

namespace snakesim::app {

namespace {

struct TuneArgs {
  std::string scenario, out, resume, joints, objective = "mean_err_pos_after_failure", optimizer = "bobyqa";
  std::vector<std::string> params, ranges, maxima, sets, modes;
  std::vector<double> times;
  std::string tune_seeds, eval_seeds, shard;
  int budget = 50, jobs = 0;
  double initial_step = 0.1;
  bool per_joint = false;
  double recovered_within = kDefaultRecoveredWithin, penalty = 10., duration = -1.;
  CLI::App* cmd = nullptr;
};

// --param KEY with the --range, --log and --tie that follow it on the command line.
std::vector<TuneParam> ParamsInOrder(const TuneArgs& a) {
  std::vector<TuneParam> params;
  size_t ranges = 0;
  for (const CLI::Option* opt : a.cmd->parse_order()) {
    const std::string name = opt->get_name();
    if (name == "--param") {
      params.push_back(TuneParam{a.params.at(params.size())});
      continue;
    }
    if (name != "--range" && name != "--log" && name != "--tie") continue;
    if (params.empty()) throw InputError(name + ": give it after the --param it belongs to");
    TuneParam& p = params.back();
    if (name == "--range") std::tie(p.lo, p.hi) = ParseTuneRange(a.ranges.at(ranges++));
    if (name == "--log") p.log = true;
    if (name == "--tie") p.tie = true;
  }
  if (ranges != a.ranges.size() || ranges != params.size())
    for (const TuneParam& p : params)
      if (p.lo == 0. && p.hi == 0.) throw InputError("--param " + p.key + ": give its --range A:B");
  return params;
}

TuneOptions MakeTuneOptions(const TuneArgs& a) {
  TuneOptions o;
  o.params = ParamsInOrder(a);
  ScenarioDocument d = LoadScenarioDocument(a.scenario);
  ScenarioOverrides ov;
  ov.add_sets(a.sets);
  if (a.duration >= 0.) ov.duration = a.duration;
  ApplyOverrides(d.doc, d.file, ov);
  ParseValidScenario(d.doc, d.file, !ov.empty());
  TuneProblem& p = o.problem;
  p.doc = d.doc, p.file = d.file;
  p.has_failure_set = !a.joints.empty() || !a.times.empty() || !a.modes.empty();
  if (!a.joints.empty() && a.joints != "all")
    for (unsigned j : ParseSeedList(a.joints, "--joints")) p.failures.joints.push_back(static_cast<int>(j));
  if (!a.times.empty()) p.failures.times = a.times;
  if (!a.modes.empty()) p.failures.modes = a.modes;
  p.objective = a.objective;
  for (const std::string& m : a.maxima) {
    const size_t eq = m.find('=');
    double v = 0.;
    size_t used = 0;
    try {
      v = std::stod(m.substr(eq == std::string::npos ? m.size() : eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (eq == std::string::npos || eq == 0 || used == 0 || eq + 1 + used != m.size())
      throw InputError("--max " + m + ": expected NAME=VALUE, e.g. max_tau_norm=5");
    p.maxima.emplace_back(m.substr(0, eq), v);
  }
  p.recovered_within = a.recovered_within;
  p.divergence_penalty = a.penalty;
  p.jobs = a.jobs;
  o.tune_seeds = ParseSeedList(a.tune_seeds, "--tune-seeds");
  o.eval_seeds = ParseSeedList(a.eval_seeds, "--eval-seeds");
  o.optimizer = a.optimizer;
  o.budget = a.budget;
  o.initial_step = a.initial_step;
  o.per_joint = a.per_joint;
  CheckTuneOptions(o);
  return o;
}

// The command line that describes the tuning (without --out, --jobs and --resume).
std::string TuneCommandLine(const TuneArgs& a, const TuneOptions& o) {
  std::string c = "snakesim tune " + a.scenario;
  for (const TuneParam& p : o.params)
    c += fmt::format(" --param {}{} --range {}:{}{}", p.key, p.tie ? " --tie" : "", p.lo, p.hi,
                     p.log ? " --log" : "");
  if (!a.joints.empty()) c += " --joints " + a.joints;
  if (!a.times.empty()) {
    c += " --times ";
    for (size_t i = 0; i < a.times.size(); ++i) c += fmt::format("{}{}", i ? "," : "", a.times[i]);
  }
  for (size_t i = 0; i < a.modes.size(); ++i) c += (i ? "," : " --modes ") + a.modes[i];
  if (!a.tune_seeds.empty()) c += " --tune-seeds " + a.tune_seeds;
  if (!a.eval_seeds.empty()) c += " --eval-seeds " + a.eval_seeds;
  c += " --objective " + a.objective;
  for (const std::string& m : a.maxima) c += " --max " + m;
  c += fmt::format(" --optimizer {} --budget {}", a.optimizer, a.budget);
  if (a.initial_step != 0.1) c += fmt::format(" --initial-step {}", a.initial_step);
  if (a.per_joint) c += " --per-joint";
  if (a.recovered_within != kDefaultRecoveredWithin)
    c += fmt::format(" --recovered-within {}", a.recovered_within);
  for (const std::string& s : a.sets) c += " --set " + s;
  if (a.duration >= 0.) c += fmt::format(" --duration {}", a.duration);
  return c;
}

// --shard I/N: shard I of the evaluation of the finished tuning in --resume DIR, into --out.
int DoTuneShard(const TuneArgs& a, TuneOptions& o) {
  const ShardSpec shard = ParseShard(a.shard);
  if (a.resume.empty() || a.out.empty())
    throw InputError("--shard " + a.shard +
                     ": give --resume DIR (the finished tuning) and --out (this shard's directory)");
  if (o.eval_seeds.empty())
    throw InputError("--shard " + a.shard + ": nothing to shard without --eval-seeds");
  if (std::filesystem::weakly_canonical(a.out) == std::filesystem::weakly_canonical(a.resume))
    throw InputError("--out " + a.out + ": is the tuning's directory; give each shard its own");
  const OutputLock lock(a.out, "--out");
  o.replay_only = true;
  const std::vector<TuneRun> runs = RunTuning(o, a.resume, true);  // the history, replayed: nothing new runs
  TuneReportMeta meta;
  meta.command = TuneCommandLine(a, o);
  meta.scenario_file = a.scenario;
  return WriteTuneEvaluationShard(a.out, o, runs, TunedDocument(o, runs), shard, meta);
}

int DoTune(const TuneArgs& a) {
  TuneOptions o = MakeTuneOptions(a);  // everything checked before anything runs
  if (!a.shard.empty()) return DoTuneShard(a, o);
  const std::string out = !a.out.empty() ? a.out : !a.resume.empty() ? a.resume : "out/tune";
  if (!a.resume.empty() && !a.out.empty() &&
      std::filesystem::weakly_canonical(a.out) != std::filesystem::weakly_canonical(a.resume))
    throw InputError("--resume " + a.resume + " --out " + a.out +
                     ": a resumed tuning continues in its own directory");
  if (!a.resume.empty() &&
      !std::filesystem::exists(std::filesystem::path(a.resume) / (o.per_joint ? "" : "history.csv")))
    throw InputError("--resume " + a.resume + ": no history.csv there (nothing to resume)");
  const OutputLock lock(out, a.resume.empty() ? "--out" : "--resume");
  o.progress = [](int k, int budget, double f, double best) {
    std::cerr << fmt::format("snakesim tune: evaluation {}/{}: objective {:.6g} (best {:.6g})\n", k, budget,
                             f, best);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<TuneRun> runs = RunTuning(o, out, !a.resume.empty());
  const auto t1 = std::chrono::steady_clock::now();
  const nlohmann::json tuned = TunedDocument(o, runs);
  std::cerr << fmt::format("snakesim tune: evaluating on {} evaluation seed(s)\n", o.eval_seeds.size());
  const TuneEvaluation e = EvaluateTuning(o, tuned);
  TuneReportMeta meta;
  meta.command = TuneCommandLine(a, o);
  meta.scenario_file = a.scenario;
  meta.wall_seconds = std::chrono::duration<double>(t1 - t0).count();
  meta.eval_wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  WriteTuneOutputs(out, o, runs, tuned, e, meta);
  std::string best;
  for (size_t k = 0; k < o.params.size() && runs.size() == 1; ++k)
    best += fmt::format("{}{} = {:.6g}", k ? ", " : "", o.params[k].key, runs[0].best[k]);
  size_t evals = 0;
  for (const TuneRun& r : runs) evals += r.history.size();
  std::cout << fmt::format(
      "tuned {} ({} tuning(s), {} evaluations){}\nwrote {}/tune.json, tune.md, tuned.json and "
      "the history\n",
      a.scenario, runs.size(), evals, best.empty() ? "" : ": " + best, out);
  if (!o.eval_seeds.empty())
    std::cout << fmt::format(
        "evaluation seeds: objective {:.6g} (scenario's) -> {:.6g} (tuned); recovered cells {}/{} -> {}/{}\n",
        e.start.objective, e.tuned.objective, e.start.recovered_cells, e.start.cells, e.tuned.recovered_cells,
        e.tuned.cells);
  return 0;
}

}  // namespace

Action AddTuneCommand(CLI::App& app) {
  auto a = std::make_shared<TuneArgs>();
  CLI::App* c = app.add_subcommand(
      "tune",
      "Tune numeric scenario keys (gains) with an NLopt optimiser over a failure set, on tuning seeds; "
      "evaluate on unseen seeds; write DIR/tune.json, tune.md, history.csv, tuned.json");
  a->cmd = c;
  c->add_option("scenario", a->scenario, "Scenario file or registered name (e.g. case2_right_turn)")
      ->required();
  c->add_option("--param", a->params,
                "A dotted numeric key to tune, e.g. controller.gains.K_w2.0 (repeatable; "
                "--range, --log, --tie after it apply to it)")
      ->required();
  c->add_option("--range", a->ranges, "The range A:B of the --param before it");
  c->add_flag("--log", "Search the --param before it on a log scale (A > 0)");
  c->add_flag("--tie", "The --param before it is an array: every entry takes the one value");
  c->add_option("--joints", a->joints,
                "Failure set: joints to fail (all, or e.g. 3,5 or 2-6); none: the scenario alone");
  c->add_option("--times", a->times, "Failure set: failure times [s], e.g. 0,25,50 (default 0)")
      ->delimiter(',')
      ->check(FiniteNumber());
  c->add_option(
       "--modes", a->modes,
       "Failure set: failure modes, e.g. free,locked (" + NameList(FailureModes()) + "; default free)")
      ->delimiter(',');
  c->add_option("--tune-seeds,--seeds", a->tune_seeds,
                "Seeds the optimiser sees, e.g. 1-5 (default: the scenario's)");
  c->add_option("--eval-seeds", a->eval_seeds,
                "Seeds of the evaluation only, disjoint from --tune-seeds, e.g. 6-15");
  c->add_option("--objective", a->objective,
                "Minimised: a metric (mean over the failure runs), recovered or "
                "recovery_ratio")
      ->capture_default_str();
  c->add_option("--max", a->maxima, "Constraint NAME=V: the metric's maximum over the runs <= V (a penalty)");
  c->add_option("--optimizer", a->optimizer,
                "bobyqa, cobyla, neldermead, sbplx (local); crs2, isres, esch (global)")
      ->capture_default_str();
  c->add_option("--budget", a->budget, "Objective evaluations (per joint with --per-joint)")
      ->capture_default_str();
  c->add_option("--initial-step", a->initial_step,
                "The local optimisers' first step, a fraction of each range (in log units with --log)")
      ->check(FiniteNumber())
      ->capture_default_str();
  c->add_flag("--per-joint", a->per_joint,
              "One tuning per joint of --joints; writes a gain schedule (controller.schedule)");
  c->add_option("--recovered-within", a->recovered_within,
                "The recovery criterion's bound (x the healthy error)")
      ->check(FiniteNumber() & CLI::Range(1., 1e6))
      ->capture_default_str();
  c->add_option("--divergence-penalty", a->penalty, "What a diverged run counts in the objective")
      ->check(FiniteNumber() & CLI::Range(1e-12, 1e12))
      ->capture_default_str();
  c->add_option("--resume", a->resume, "Continue the tuning in DIR from its history.csv (the same options)");
  c->add_option("--out", a->out, "Output directory (default out/tune; with --resume: DIR)");
  c->add_option("--jobs", a->jobs, "Parallel runs per evaluation (default: all cores)")
      ->check(CLI::Range(1, 1024));
  c->add_option(
      "--shard", a->shard,
      "With --resume DIR of a finished tuning: run only shard I/N of its evaluation into --out (a Slurm "
      "array); snakesim merge writes tune.md");
  c->add_option("--set", a->sets, "Override a scenario key, KEY=VALUE; repeatable");
  c->add_option("--duration", a->duration, "Override the duration [s]")
      ->check(FiniteNumber() & CLI::Range(0., 1e7));
  return [c, a]() -> int {
    if (!c->parsed()) return -1;
    return DoTune(*a);
  };
}

}  // namespace snakesim::app
