// `snakesim tune`'s core (batch/tune.h): the parameters' scaling and edits, the protocol (no evaluation seed
// is ever run while tuning), the objective, resuming an interrupted tuning bit for bit, and --per-joint's
// schedule.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "batch/tune.h"
#include "io/input_error.h"
#include "io/scenario_file.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

// Case 2's right turn on the model plant with the true state, 4 s, joint 5 failing at 2 s: quick runs.
TuneOptions SmallTuning() {
  TuneOptions o;
  TuneProblem& p = o.problem;
  p.file = ResolveScenarioPath("case2_right_turn_truth");
  p.doc = LoadScenarioJson(p.file);
  p.doc["duration"] = 4.;
  p.doc["plant"]["type"] = "model";
  p.has_failure_set = true;
  p.failures.joints = {5};
  p.failures.times = {2.};
  p.jobs = 2;
  o.params = {TuneParam{"controller.gains.K_phi", 1., 100., true, true},
              TuneParam{"controller.gains.K_w2.0", 50., 2000., true, false}};
  o.tune_seeds = {1};
  o.eval_seeds = {2};
  o.budget = 4;
  return o;
}

std::string ReadText(const std::string& path) { return test::Slurp(path); }

TEST(TuneParams, ScalingIsInvertibleAndTiedArraysTakeOneValue) {
  const TuneParam lin{"a", 2., 6., false, false}, lg{"b", 1., 100., true, false};
  EXPECT_DOUBLE_EQ(TuneValueOf(lin, 0.25), 3.);
  EXPECT_NEAR(TuneValueOf(lg, 0.5), 10., 1e-12);
  EXPECT_NEAR(TuneUnitOf(lg, TuneValueOf(lg, 0.3)), 0.3, 1e-12);
  EXPECT_EQ(TuneUnitOf(lin, 100.), 1.);  // clipped
  TuneOptions o = SmallTuning();
  const std::vector<double> start = TuneStartValues(o.problem.doc, o.problem.file, o.params);
  EXPECT_DOUBLE_EQ(start[0], (10. + 8 * 20.) / 9.);  // the mean of the paper's K_phi
  EXPECT_EQ(start[1], 400.);
  const nlohmann::json d = ApplyTuneValues(o.problem.doc, o.problem.file, o.params, {7., 123.});
  const Scenario s = ParseScenario(d, "edited");
  EXPECT_EQ(s.gains.K_phi, Eigen::VectorXd::Constant(9, 7.));
  EXPECT_EQ(s.gains.K_w2, Eigen::Vector3d(123., 400., 45.));
  o.params[1].key = "controller.gains.K_w3.0";
  EXPECT_THROW(TuneStartValues(o.problem.doc, o.problem.file, o.params), InputError);
}

TEST(TuneProtocol, NoEvaluationSeedIsEverRunWhileTuning) {
  TuneOptions o = SmallTuning();
  o.tune_seeds = {1, 3};
  o.eval_seeds = {2, 4};
  o.budget = 3;
  std::set<unsigned> tuning, evaluation;
  std::set<unsigned>* into = &tuning;
  o.problem.observe = [&into](const Scenario& s) { into->insert(s.seed); };
  const std::string dir = test::TempDir("tune_protocol");
  const std::vector<TuneRun> runs = RunTuning(o, dir, false);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].history.size(), 3u);
  EXPECT_EQ(tuning, (std::set<unsigned>{1, 3}));
  into = &evaluation;
  const TuneEvaluation e = EvaluateTuning(o, TunedDocument(o, runs));
  EXPECT_EQ(evaluation, (std::set<unsigned>{2, 4}));
  EXPECT_EQ(e.start.runs, 4);  // 2 seeds x (baseline + joint 5 at 2 s)
  EXPECT_EQ(e.start.cells, 1);
  // Overlapping seeds are refused before anything runs.
  o.eval_seeds = {3};
  try {
    RunTuning(o, dir, false);
    ADD_FAILURE() << "overlapping seeds accepted";
  } catch (const InputError& ex) {
    EXPECT_NE(std::string(ex.what()).find("seed 3 is also a tuning seed"), std::string::npos) << ex.what();
  }
}

TEST(TuneObjective, MetricsRecoveryAndConstraintsScoreTheRuns) {
  TuneOptions o = SmallTuning();
  const std::vector<AtlasRow> rows = RunTuneSet(o.problem, o.problem.doc, {1});
  ASSERT_EQ(rows.size(), 2u);  // the baseline, then joint 5 at 2 s
  TuneProblem p = o.problem;
  const TuneScore s = ScoreTuneRows(p, rows);
  EXPECT_EQ(s.objective, rows[1].metrics.get("mean_err_pos_after_failure"));
  EXPECT_EQ(s.healthy, rows[0].metrics.get("mean_err_pos"));
  p.objective = "recovered";
  EXPECT_EQ(ScoreTuneRows(p, rows).objective, rows[1].recovered ? -1. : 0.);
  p.objective = "recovery_ratio";
  EXPECT_DOUBLE_EQ(ScoreTuneRows(p, rows).objective, rows[1].recovery_ratio);
  p.objective = "mean_err_pos";
  const double tau = std::max(rows[0].metrics.get("max_tau_norm"), rows[1].metrics.get("max_tau_norm"));
  p.maxima = {{"max_tau_norm", tau / 2.}};
  const TuneScore c = ScoreTuneRows(p, rows);
  EXPECT_DOUBLE_EQ(c.penalty, p.divergence_penalty * 1.);  // max / bound − 1 = 1
  EXPECT_DOUBLE_EQ(c.objective, rows[1].metrics.get("mean_err_pos") + c.penalty);
  p.maxima = {
      {"tau_norm", tau / 2.}};  // the spelling: the per-step ‖τ‖, whose maximum is max_tau_norm
  EXPECT_DOUBLE_EQ(ScoreTuneRows(p, rows).penalty, c.penalty);
  // healthy_M: the baselines only.
  p.maxima = {{"healthy_mean_err_pos", rows[0].metrics.get("mean_err_pos") / 2.}};
  EXPECT_DOUBLE_EQ(ScoreTuneRows(p, rows).penalty, p.divergence_penalty * 1.);
  p.maxima = {{"healthy_mean_err_pos", rows[0].metrics.get("mean_err_pos")}};
  EXPECT_EQ(ScoreTuneRows(p, rows).penalty, 0.);
  p.objective = "mean_err_pos_aftr_failure";
  EXPECT_THROW(CheckTuneProblem(p), InputError);
}

TEST(TuneResume, AnInterruptedTuningResumesBitForBit) {
  const TuneOptions o = SmallTuning();
  const std::string full = test::TempDir("tune_full"), cut = test::TempDir("tune_cut");
  const std::vector<TuneRun> a = RunTuning(o, full, false);
  ASSERT_EQ(a[0].history.size(), 4u);
  // The same tuning, stopped after two evaluations (as by SIGINT: the history holds what was finished)...
  TuneOptions stop = o;
  stop.progress = [](int k, int, double, double) {
    if (k == 2) throw std::runtime_error("interrupted");
  };
  EXPECT_THROW(RunTuning(stop, cut, false), std::runtime_error);
  const std::string history = cut + "/history.csv";
  {
    std::ofstream f(history, std::ios::app);
    f << "3,0.5,0.5";  // a line cut by the interruption: dropped on resume
  }
  // ... and resumed: the same evaluations, the same file.
  const std::vector<TuneRun> b = RunTuning(o, cut, true);
  EXPECT_EQ(b[0].resumed, 2);
  EXPECT_EQ(ReadText(history), ReadText(full + "/history.csv"));
  EXPECT_EQ(b[0].best, a[0].best);
  // Another tuning's history is refused.
  TuneOptions other = o;
  other.params[0].lo = 2.;
  EXPECT_THROW(RunTuning(other, cut, true), InputError);
}

TEST(TunePerJoint, OneTuningPerJointMakesTheSchedule) {
  TuneOptions o = SmallTuning();
  o.per_joint = true;
  o.problem.failures.joints = {3, 5};
  o.budget = 2;
  const std::string dir = test::TempDir("tune_per_joint");
  const std::vector<TuneRun> runs = RunTuning(o, dir, false);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].joints, std::vector<int>{5});
  EXPECT_TRUE(std::filesystem::exists(dir + "/joint_3/history.csv"));
  const Scenario s = ParseScenario(TunedDocument(o, runs), "tuned");
  ASSERT_EQ(s.schedule.size(), 2u);
  EXPECT_EQ(s.schedule[0].failed, std::vector<int>{2});
  EXPECT_EQ(s.schedule[1].gains.K_w2(0), runs[1].best[1]);
  EXPECT_EQ(s.gains.K_w2(0), 400.);  // the healthy gains stay the scenario's
  o.params.push_back(TuneParam{"reference.speed", 0.05, 0.2, false, false});
  EXPECT_THROW(CheckTuneOptions(o), InputError);
}

}  // namespace
}  // namespace snakesim
