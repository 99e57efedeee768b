#include "batch/tune.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <nlopt.hpp>
#include <sstream>

#include "io/input_error.h"
#include "io/scenario_file.h"

namespace snakesim {

namespace fs = std::filesystem;

namespace {

nlopt::algorithm AlgorithmOf(const std::string& name) {
  if (name == "bobyqa") return nlopt::LN_BOBYQA;
  if (name == "cobyla") return nlopt::LN_COBYLA;
  if (name == "neldermead") return nlopt::LN_NELDERMEAD;
  if (name == "sbplx") return nlopt::LN_SBPLX;
  if (name == "crs2") return nlopt::GN_CRS2_LM;
  if (name == "isres") return nlopt::GN_ISRES;
  return nlopt::GN_ESCH;
}

std::string ResultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval reached";
    case nlopt::FTOL_REACHED:
      return "ftol reached";
    case nlopt::XTOL_REACHED:
      return "xtol reached (converged)";
    case nlopt::MAXEVAL_REACHED:
      return "budget reached";
    case nlopt::MAXTIME_REACHED:
      return "maxtime reached";
    default:
      return fmt::format("nlopt result {}", static_cast<int>(r));
  }
}

std::string HistoryLine(const TuneEval& e) {
  std::string s = std::to_string(e.index);
  for (double u : e.u) s += fmt::format(",{}", u);
  for (double v : e.values) s += fmt::format(",{}", v);
  const TuneScore& c = e.score;
  s += fmt::format(",{},{},{},{},{},{},{},{}", c.objective, c.penalty, c.mean_after, c.healthy,
                   c.recovered_cells, c.cells, c.diverged, c.runs);
  for (double m : c.maxima) s += fmt::format(",{}", m);
  return s;
}

// The complete lines of a history file (a last line without its newline, cut by an interruption, is not):
// each one's u and objective. Throws InputError when the header is not this tuning's.
std::vector<TuneEval> ReadHistory(const std::string& path, const std::string& header, int d) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::vector<TuneEval> out;
  size_t start = 0;
  int line_no = 0;
  while (true) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // no newline: an unfinished line
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (++line_no == 1) {
      if (line != header)
        throw InputError(path + ": its header is not this tuning's (other parameters or constraints):\n  " +
                         line + "\nexpected\n  " + header);
      continue;
    }
    std::vector<double> f;
    std::stringstream ls(line);
    std::string item;
    while (std::getline(ls, item, ',')) f.push_back(std::strtod(item.c_str(), nullptr));
    if (static_cast<int>(f.size()) < 1 + 2 * d + 1)
      throw InputError(fmt::format("{}:{}: too few fields", path, line_no));
    TuneEval e;
    e.index = static_cast<int>(f[0]);
    if (e.index != line_no - 1)
      throw InputError(fmt::format("{}:{}: evaluation {} out of order", path, line_no, e.index));
    e.u.assign(f.begin() + 1, f.begin() + 1 + d);
    e.values.assign(f.begin() + 1 + d, f.begin() + 1 + 2 * d);
    e.score.objective = f[1 + 2 * d];
    e.line = line;
    out.push_back(std::move(e));
  }
  return out;
}

struct Optimisation {
  const TuneOptions* o = nullptr;
  TuneProblem problem;
  std::string path;
  std::FILE* file = nullptr;
  std::vector<TuneEval> replay;
  TuneRun run;
  std::exception_ptr error;
  nlopt::opt* opt = nullptr;
  std::vector<double> u0;  // the start's coordinates

  double evaluate(const std::vector<double>& u) {
    const int k = static_cast<int>(run.history.size());
    TuneEval e;
    e.index = k + 1;
    e.u = u;
    // At the start's coordinate, the start's value itself (exp(log x) is not always x to the last bit).
    for (size_t i = 0; i < u.size(); ++i)
      e.values.push_back(u[i] == u0[i] && run.start[i] >= o->params[i].lo && run.start[i] <= o->params[i].hi
                             ? run.start[i]
                             : TuneValueOf(o->params[i], u[i]));
    if (k >= static_cast<int>(replay.size()) && o->replay_only)
      throw InputError(fmt::format("{}: the tuning is not finished ({} evaluations, the optimiser asks for more): "
                                   "finish it (snakesim tune … --resume DIR), then shard its evaluation",
                                   path, replay.size()));
    if (k < static_cast<int>(replay.size())) {
      if (replay[k].u != u)
        throw InputError(fmt::format(
            "{}: evaluation {} was at a different point than this tuning asks for: the history is of another "
            "tuning (other options or another snakesim); resume with the options it was run with",
            path, k + 1));
      e = replay[k];
      ++run.resumed;
    } else {
      const nlohmann::json d = ApplyTuneValues(problem.doc, problem.file, o->params, e.values);
      e.score = ScoreTuneRows(problem, RunTuneSet(problem, d, o->tune_seeds));
      e.line = HistoryLine(e);
      const std::string line = e.line + "\n";
      if (std::fwrite(line.data(), 1, line.size(), file) != line.size() || std::fflush(file) != 0)
        throw InputError(path + ": cannot append to the history");
    }
    if (run.history.empty() || e.score.objective < run.best_objective)
      run.best_objective = e.score.objective, run.best_index = e.index, run.best = e.values;
    run.history.push_back(e);
    if (o->progress) o->progress(e.index, o->budget, e.score.objective, run.best_objective);
    return e.score.objective;
  }

  static double Call(unsigned, const double* x, double*, void* data) {
    auto* self = static_cast<Optimisation*>(data);
    try {
      return self->evaluate(std::vector<double>(x, x + self->o->params.size()));
    } catch (...) {
      self->error = std::current_exception();
      self->opt->force_stop();
      return HUGE_VAL;
    }
  }
};

TuneRun Optimise(const TuneOptions& o, const TuneProblem& problem, const std::string& dir,
                 const std::string& rel, bool resume) {
  Optimisation z;
  z.o = &o;
  z.problem = problem;
  z.path = (fs::path(dir) / rel).string();
  z.run.history_file = rel;
  z.run.start = TuneStartValues(problem.doc, problem.file, o.params);
  const int d = static_cast<int>(o.params.size());
  const std::string header = TuneHistoryHeader(o);
  fs::create_directories(fs::path(z.path).parent_path());
  if (resume) z.replay = ReadHistory(z.path, header, d);
  // The file again from its complete lines (an interrupted last line is dropped), then appended to.
  z.file = std::fopen(z.path.c_str(), "wb");
  if (!z.file) throw InputError(z.path + ": cannot write the history");
  std::string head = header + "\n";
  for (const TuneEval& e : z.replay) head += e.line + "\n";
  std::fwrite(head.data(), 1, head.size(), z.file);
  std::fflush(z.file);
  nlopt::srand(o.rng_seed);
  nlopt::opt opt(AlgorithmOf(o.optimizer), static_cast<unsigned>(d));
  z.opt = &opt;
  opt.set_lower_bounds(std::vector<double>(d, 0.));
  opt.set_upper_bounds(std::vector<double>(d, 1.));
  opt.set_min_objective(&Optimisation::Call, &z);
  opt.set_maxeval(o.budget);
  opt.set_xtol_rel(1e-10);
  opt.set_initial_step(std::vector<double>(d, o.initial_step));
  std::vector<double> u;
  for (int i = 0; i < d; ++i) u.push_back(TuneUnitOf(o.params[i], z.run.start[i]));
  z.u0 = u;
  double f = 0.;
  try {
    z.run.stop = ResultName(opt.optimize(u, f));
  } catch (const nlopt::forced_stop&) {
    z.run.stop = "stopped";
  } catch (const nlopt::roundoff_limited&) {
    z.run.stop = "roundoff limited";
  } catch (const std::exception& e) {
    if (!z.error) {
      std::fclose(z.file);
      throw InputError(std::string("tune: the optimiser failed: ") + e.what());
    }
  }
  std::fclose(z.file);
  if (z.error) std::rethrow_exception(z.error);
  if (z.run.history.empty()) throw InputError("tune: the optimiser evaluated nothing");
  return z.run;
}

}  // namespace

const std::vector<std::string>& TuneOptimizerNames() {
  static const std::vector<std::string> names = {"bobyqa", "cobyla", "neldermead", "sbplx",
                                                 "crs2",   "isres",  "esch"};
  return names;
}

std::string TuneHistoryHeader(const TuneOptions& o) {
  std::string h = "eval";
  for (const TuneParam& p : o.params) h += ",u:" + p.key;
  for (const TuneParam& p : o.params) h += "," + p.key;
  h += ",objective,penalty,mean_err_pos_after_failure,healthy_mean_err_pos,recovered_cells,cells,diverged,"
       "runs";
  for (const auto& [name, limit] : o.problem.maxima) h += fmt::format(",max:{}<={}", name, limit);
  return h;
}

void CheckTuneOptions(const TuneOptions& o) {
  CheckTuneProblem(o.problem);
  const std::vector<std::string>& names = TuneOptimizerNames();
  if (std::find(names.begin(), names.end(), o.optimizer) == names.end()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError("--optimizer " + o.optimizer + ": one of " + list);
  }
  if (!(o.initial_step > 0. && o.initial_step <= 0.5))
    throw InputError(
        fmt::format("--initial-step {}: must be in (0, 0.5] (a fraction of each range)", o.initial_step));
  if (o.budget < 1 || o.budget > 1000000)
    throw InputError(fmt::format("--budget {}: must be 1 to 1000000", o.budget));
  for (unsigned t : o.tune_seeds)
    for (unsigned e : o.eval_seeds)
      if (t == e)
        throw InputError(
            fmt::format("--eval-seeds: seed {} is also a tuning seed (--tune-seeds): the evaluation "
                        "seeds must be unseen by the optimiser",
                        t));
  for (const TuneParam& p : o.params)
    if (o.per_joint && p.key.rfind("controller.gains.", 0) != 0)
      throw InputError(
          "--per-joint: --param " + p.key +
          ": a gain schedule holds controller.gains keys only (K_w1, K_w2, K_phi, torque_limit)");
  if (o.per_joint && !o.problem.has_failure_set)
    throw InputError("--per-joint: needs a failure set (--joints, --times or --modes): one tuning per joint");
  TuneStartValues(o.problem.doc, o.problem.file, o.params);
}

std::vector<TuneRun> RunTuning(const TuneOptions& o, const std::string& out_dir, bool resume) {
  CheckTuneOptions(o);
  TuneOptions oo = o;
  const Scenario base = ParseScenario(o.problem.doc, o.problem.file);
  if (oo.tune_seeds.empty()) oo.tune_seeds.push_back(base.seed);
  std::vector<TuneRun> runs;
  if (!o.per_joint) {
    runs.push_back(Optimise(oo, oo.problem, out_dir, "history.csv", resume));
    return runs;
  }
  const FailureSet set = MakeFailureSet(o.problem.failures, base.robot.n, base.duration, o.problem.file);
  for (int j : set.joints) {
    TuneProblem p = oo.problem;
    p.failures.joints = {j};
    TuneRun r = Optimise(oo, p, out_dir, fmt::format("joint_{}/history.csv", j), resume);
    r.label = fmt::format("joint {}", j);
    r.joints = {j};
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace snakesim

namespace snakesim {

nlohmann::json TunedDocument(const TuneOptions& o, const std::vector<TuneRun>& runs) {
  const TuneProblem& p = o.problem;
  const Scenario base = ParseScenario(p.doc, p.file);
  nlohmann::json d = p.doc;
  if (!o.per_joint) {
    d = ApplyTuneValues(p.doc, p.file, o.params, runs.at(0).best);
  } else {
    nlohmann::json schedule = nlohmann::json::array();
    for (const TuneRun& r : runs) {
      const nlohmann::json t = ApplyTuneValues(p.doc, p.file, o.params, r.best);
      schedule.push_back({{"failed", r.joints}, {"gains", t["controller"]["gains"]}});
    }
    d["controller"]["schedule"] = schedule;
  }
  d["name"] = base.name + "_tuned";
  d["description"] = fmt::format("{} with the gains of `snakesim tune` ({}{}, {} evaluations{}).", base.name,
                                 o.optimizer, o.per_joint ? ", one set per joint: controller.schedule" : "",
                                 o.budget, o.per_joint ? " per joint" : "");
  return d;
}

TuneEvaluation EvaluateTuning(const TuneOptions& o, const nlohmann::json& tuned_doc) {
  TuneEvaluation e;
  if (o.eval_seeds.empty()) return e;
  e.start_rows = RunTuneSet(o.problem, o.problem.doc, o.eval_seeds);
  e.tuned_rows = RunTuneSet(o.problem, tuned_doc, o.eval_seeds);
  e.start = ScoreTuneRows(o.problem, e.start_rows);
  e.tuned = ScoreTuneRows(o.problem, e.tuned_rows);
  return e;
}

}  // namespace snakesim
