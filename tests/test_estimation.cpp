// The EKF in the loop with the paper's noise (Sec. V): the paper scenarios track with the estimate as they
// did with the true state, the estimate follows the truth (also the unmeasured angle of a failed joint), a
// fixed seed repeats a run byte for byte and another seed changes it, the estimator and noise keys are
// validated, and a filter that blows up stops the run as divergence.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "batch/run.h"
#include "io/scenario_file.h"
#include "io/trace_csv.h"
#include "sim/angles.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::PaperFigure;
using test::Slurp;
using test::TempDir;

using nlohmann::json;

Scenario Paper(const std::string& name) {
  return LoadScenario(std::string(SNAKESIM_SOURCE_DIR) + "/assets/scenarios/paper/" + name + ".json");
}

TEST(Estimation, Case1RightTurnWithEkfAndNoiseTracksWithinTwiceThePaperErrors) {
  const Scenario s = Paper("case1_right_turn");
  ASSERT_EQ(s.estimator, EstimatorKind::kEkf);
  ASSERT_EQ(s.plant.type, PlantType::kBox2d);
  ASSERT_GT(s.noise.torque_sigma, 0.);
  ASSERT_GT(s.noise.measurement_sigma, 0.);
  const RunResult r = RunScenario(s);
  const Metrics& m = r.metrics;
  ASSERT_FALSE(m.diverged) << m.divergence;
  EXPECT_EQ(m.get("duration"), 100.);
  EXPECT_LE(m.get("max_err_x"), 2. * PaperFigure(s, "max_err_x"));
  EXPECT_LE(m.get("max_err_y"), 2. * PaperFigure(s, "max_err_y"));
  EXPECT_LE(m.get("mean_err_theta"), 2. * PaperFigure(s, "mean_err_theta"));
  EXPECT_NEAR(m.get("t_max_err_theta"), 50., 0.1);
  EXPECT_LT(m.get("final_err_pos"), 0.5);
  // The estimate: well inside the measurement noise (σ_y = 1 cm) on the head position.
  EXPECT_LT(m.get("rms_est_err_pos"), 0.02);
  EXPECT_GT(m.get("rms_est_err_pos"), 0.);
  EXPECT_LT(m.get("rms_est_err_phi"), 0.05);
  std::cout << "  " << SummaryLine(m, s, r.wall_seconds) << "\n";
}

TEST(Estimation, Case2UnmeasuredFailedJointAngleIsEstimated) {
  const Scenario s = Paper("case2_right_turn");
  ASSERT_EQ(s.estimator, EstimatorKind::kEkf);
  ASSERT_EQ(s.failures.size(), 1u);
  const int k = 3 + s.failures[0].joint;  // φ_5 in q
  double sum2 = 0.;
  long rows = 0;
  RunOptions opt;
  opt.on_step = [&](const Simulation& sim) {
    const TraceRow& row = sim.last_row();
    // The simulation tells the estimator that φ_5 is not measured.
    const double e = WrapAngle(row.estimate.q(k) - row.x.q(k));
    sum2 += e * e;
    ++rows;
    return true;
  };
  const RunResult r = RunScenario(s, opt);
  ASSERT_FALSE(r.metrics.diverged) << r.metrics.divergence;
  ASSERT_GT(rows, 0);
  const double rms5 = std::sqrt(sum2 / rows);
  std::cout << "  case2_right_turn: RMS(phihat_5 - phi_5) = " << rms5 << " rad over " << rows << " steps; "
            << SummaryLine(r.metrics, s, r.wall_seconds) << "\n";
  EXPECT_LT(rms5, 0.05);
  EXPECT_LE(r.metrics.get("max_err_x"), 2. * PaperFigure(s, "max_err_x"));
  EXPECT_LE(r.metrics.get("max_err_y"), 2. * PaperFigure(s, "max_err_y"));
}

// A short Case 1 run written to DIR/trace.csv.
std::string TraceOf(Scenario s, unsigned seed, const std::string& dir) {
  s.seed = seed;
  s.duration = 3.;
  RunOptions o;
  o.out_dir = dir;
  const RunResult r = RunScenario(s, o);
  EXPECT_FALSE(r.metrics.diverged) << r.metrics.divergence;
  return Slurp(r.trace_path);
}

TEST(Estimation, FixedSeedRepeatsTheTraceByteForByteAndAnotherSeedChangesIt) {
  const Scenario s = Paper("case1_right_turn");
  const std::string dir = TempDir("seed");
  const std::string a = TraceOf(s, 7, dir + "/a");
  const std::string b = TraceOf(s, 7, dir + "/b");
  const std::string c = TraceOf(s, 8, dir + "/c");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "same seed, different trace.csv";
  EXPECT_FALSE(a == c) << "different seeds, same trace.csv";
  // reset() starts the noise over: a reset simulation repeats its first run.
  Scenario s7 = s;
  s7.seed = 7;
  Simulation sim(s7);
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(sim.step());
  const std::string first = TraceLine(sim.last_row());
  sim.reset();
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(sim.step());
  EXPECT_EQ(TraceLine(sim.last_row()), first);
  std::filesystem::remove_all(dir);
}

TEST(Estimation, TraceHasTheEstimateBesideTheTruth) {
  const std::vector<std::string> cols = TraceColumns(3);
  // The estimate and the command follow the failed flags, then the contact forces (one per link) and the
  // measured joint angles (one per joint).
  const std::vector<std::string> tail(cols.end() - 17, cols.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"xhat_h", "yhat_h", "thetahat_1", "phihat_1", "phihat_2",
                                            "dxhat_h", "dyhat_h", "dthetahat_1", "dphihat_1", "dphihat_2",
                                            "tau_cmd_1", "tau_cmd_2", "contact_force_1", "contact_force_2",
                                            "contact_force_3", "y_phi_1", "y_phi_2"}));
  Scenario s = Paper("case2_right_turn");
  s.duration = 0.5;
  Simulation sim(s);
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(sim.step());
  const std::string line = TraceLine(sim.last_row());
  std::vector<double> v;
  std::stringstream ss(line);
  for (std::string x; std::getline(ss, x, ',');) v.push_back(std::stod(x));
  const std::vector<std::string> c = TraceColumns(s.robot.n);
  ASSERT_EQ(v.size(), c.size());
  const auto at = [&](const std::string& name) { return v[std::find(c.begin(), c.end(), name) - c.begin()]; };
  EXPECT_EQ(at("phihat_5"), sim.last_row().estimate.q(7));
  EXPECT_EQ(at("dxhat_h"), sim.last_row().estimate.qd(0));
  EXPECT_EQ(at("tau_cmd_3"), sim.last_row().tau_cmd(2));
  EXPECT_EQ(at("tau_cmd_5"), 0.);           // joint 5 failed: nothing commanded
  EXPECT_NE(at("tau_cmd_3"), at("tau_3"));  // the plant receives the command plus torque noise
  EXPECT_NE(at("xhat_h"), at("x_h"));       // noisy measurements: the estimate is not the truth
  EXPECT_NEAR(at("xhat_h"), at("x_h"), 0.02);
  EXPECT_NEAR(at("phihat_5"), at("phi_5"), 0.05);
}

TEST(Estimation, TruthWithNoiseFeelsOnlyTheTorqueNoise) {
  Scenario s = Paper("case1_right_turn_truth");
  s.duration = 2.;
  const Metrics quiet = RunScenario(s).metrics;
  s.noise.measurement_sigma = 0.5;  // the truth estimator ignores the measurement
  const Metrics meas = RunScenario(s).metrics;
  EXPECT_EQ(meas.get("final_x_h"), quiet.get("final_x_h"));
  EXPECT_EQ(meas.get("rms_est_err_pos"), 0.);
  s.noise.torque_sigma = 1e-3;
  const Metrics torque = RunScenario(s).metrics;
  EXPECT_NE(torque.get("final_x_h"), quiet.get("final_x_h"));
}

TEST(Estimation, FailedJointsGetNoTorqueNoise) {
  Scenario s = Paper("case2_right_turn");
  s.duration = 0.2;
  s.noise.torque_sigma = 0.1;
  RunOptions o;
  o.on_step = [](const Simulation& sim) {
    EXPECT_EQ(sim.last_row().tau(4), 0.);
    EXPECT_NE(sim.last_row().tau(3), sim.last_row().tau_cmd(3));  // an active joint gets the noise
    return true;
  };
  RunScenario(s, o);
}

TEST(Estimation, DivergingFilterStopsTheRunWithAMessage) {
  Scenario s = Paper("case1_right_turn");
  s.duration = 1.;
  // Unphysical sensors (not allowed in a file): an infinite measurement makes the estimate non-finite.
  s.noise.measurement_sigma = std::numeric_limits<double>::infinity();
  const RunResult r = RunScenario(s);
  ASSERT_TRUE(r.metrics.diverged);
  EXPECT_NE(r.metrics.divergence.find("EKF diverged"), std::string::npos) << r.metrics.divergence;
  EXPECT_NE(r.metrics.divergence.find("t = 0 s"), std::string::npos) << r.metrics.divergence;
  EXPECT_EQ(r.metrics.get("control_steps"), 0.);
}

// Parsing `patch` merged into a cost-descent scenario must fail naming the file and each string in `names`.
void ExpectEstimatorError(const json& patch, const std::vector<std::string>& names) {
  json j = json::parse(R"({"controller": {"type": "cost_descent"}, "reference": {"type": "right_turn"}})");
  j.merge_patch(patch);
  try {
    ParseScenario(j, "tests/est.json");
    ADD_FAILURE() << "accepted: " << patch.dump();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("tests/est.json"), std::string::npos) << msg;
    for (const std::string& n : names)
      EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
  }
}

TEST(Estimation, EstimatorAndNoiseKeysAreReadAndValidated) {
  const Scenario s = ParseScenario(json::parse(R"({
    "seed": 42,
    "estimator": {"type": "ekf", "sigma_tau": 2e-3, "sigma_meas": 0.02, "initial_std_pos": 0.05,
                  "initial_std_angle": 0.06, "initial_std_vel": 0.2, "initial_std_rate": 0.7,
                  "process_noise_pos": 1e-4, "process_noise_angle": 2e-4, "process_noise_vel": 0.1,
                  "process_noise_rate": 1.0, "max_substep": 5e-4, "transition": "rk4", "jacobian": "autodiff",
                  "covariance_update": "joseph", "wrap_angle_innovation": false, "jacobian_every": 3,
                  "mean": "rk4"},
    "noise": {"torque_sigma": 1e-3, "measurement_sigma": 1e-2}
  })"),
                                   "tests/est.json");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.estimator, EstimatorKind::kEkf);
  EXPECT_EQ(s.ekf.sigma_tau, 2e-3);
  EXPECT_EQ(s.ekf.sigma_meas, 0.02);
  EXPECT_EQ(s.ekf.initial_std_pos, 0.05);
  EXPECT_EQ(s.ekf.initial_std_angle, 0.06);
  EXPECT_EQ(s.ekf.initial_std_vel, 0.2);
  EXPECT_EQ(s.ekf.initial_std_rate, 0.7);
  EXPECT_EQ(s.ekf.process_noise_pos, 1e-4);
  EXPECT_EQ(s.ekf.process_noise_angle, 2e-4);
  EXPECT_EQ(s.ekf.process_noise_vel, 0.1);
  EXPECT_EQ(s.ekf.process_noise_rate, 1.0);
  EXPECT_EQ(s.ekf.max_substep, 5e-4);
  EXPECT_EQ(s.ekf.transition, TransitionJacobian::kRk4);
  EXPECT_EQ(s.ekf.jacobian, JacobianMethod::kAutoDiff);
  EXPECT_EQ(s.ekf.covariance_update, CovarianceUpdate::kJoseph);
  EXPECT_FALSE(s.ekf.wrap_angle_innovation);
  EXPECT_EQ(s.ekf.jacobian_every, 3);
  EXPECT_EQ(s.ekf.mean, MeanPropagation::kRk4);
  EXPECT_EQ(s.noise.torque_sigma, 1e-3);
  EXPECT_EQ(s.noise.measurement_sigma, 1e-2);
  // Defaults: the true state, no noise.
  const Scenario d = ParseScenario(json::object(), "tests/est.json");
  EXPECT_EQ(d.estimator, EstimatorKind::kTruth);
  EXPECT_EQ(d.noise.torque_sigma, 0.);
  EXPECT_EQ(d.noise.measurement_sigma, 0.);

  ExpectEstimatorError({{"estimator", {{"type", "kalman"}}}}, {"estimator.type", "kalman", "truth", "ekf"});
  ExpectEstimatorError({{"estimator", {{"type", "truth"}, {"sigma_meas", 0.1}}}},
                       {"estimator.sigma_meas", "'ekf'"});
  ExpectEstimatorError({{"estimator", {{"type", "ekf"}, {"sigma_meas", 0}}}}, {"estimator.sigma_meas", "0"});
  ExpectEstimatorError({{"estimator", {{"type", "ekf"}, {"initial_std_rate", -1}}}},
                       {"estimator.initial_std_rate"});
  ExpectEstimatorError({{"estimator", {{"type", "ekf"}, {"transition", "euler2"}}}},
                       {"estimator.transition", "rk4"});
  ExpectEstimatorError({{"estimator", {{"type", "ekf"}, {"jacobian_every", 0}}}},
                       {"estimator.jacobian_every", "0"});
  ExpectEstimatorError({{"estimator", {{"type", "ekf"}, {"mean", "euler"}}}}, {"estimator.mean", "taylor2"});
  ExpectEstimatorError({{"estimator", {{"type", "ekf"}, {"proces_noise_rate", 1}}}},
                       {"estimator.proces_noise_rate", "process_noise_rate"});
  ExpectEstimatorError({{"noise", {{"torque_sigma", -1e-3}}}}, {"noise.torque_sigma", "-0.001"});
  ExpectEstimatorError({{"noise", {{"measurement_sigma", "big"}}}}, {"noise.measurement_sigma"});
  ExpectEstimatorError({{"noise", {{"sigma", 1}}}}, {"noise.sigma"});
  ExpectEstimatorError({{"seed", -1}}, {"seed", "-1"});
}

}  // namespace
}  // namespace snakesim
