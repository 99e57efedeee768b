// The EKF's default against the exact filter (estimator.mean rk4, jacobian_every 1) (issue 23, "The
// estimator first"), in two experiments:
//  - Paired: the closed loop runs with the exact filter, and shadow filters with other settings are fed the
//    same measurements and torques step by step; their estimation errors along the same trajectory differ
//    only by the filters' approximations (no closed-loop divergence between the runs). This is what tells
//    which approximation costs accuracy.
//  - Closed loop: each setting drives its own run (scripts/ekf_accuracy_grid.py over the whole grid,
//    docs/reproduction/ekf_accuracy.md). Not in CI: over 20 s and three seeds the two filters' tracking
//    differs by more than 5 % in either direction (measured: mean e_pos 0.2457 against 0.2330 m on the n = 15
//    Case 3 runs below), so a CI bound on it would test the seeds, not the filter; the grid's means over ten
//    seeds are what docs/reproduction/ekf_accuracy.md reports, cells over 5 % included.
// The CI subset (model plant, the first 20 s): the paper's Case 3 right turn (Table II plant against the
// Table I model, joint 5 free) at n = 15, seeds 1-3, and at n = 20, seed 1; Case 3's sine without its failure
// at n = 20; Case 2 at n = 10. It checks, per run, the paired RMS joint-angle estimation error of the default
// within 5 % of the exact filter's, and that the bound can fail (a Jacobian kept for a second misses it).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "io/assets.h"
#include "io/scenario_file.h"
#include "sim/angles.h"
#include "sim/ekf.h"
#include "sim/metrics.h"
#include "sim/simulation.h"

namespace snakesim {
namespace {

struct EkfCell {
  const char* scenario;
  int n;
  bool keep_failure;
  unsigned seed;
};

struct EkfFilterSetting {
  const char* label;
  MeanPropagation mean;
  int every;
};

Scenario EkfCellScenario(const EkfCell& c, double duration) {
  Scenario s = LoadScenario(ResolveScenarioPath(c.scenario));
  s.plant.type = PlantType::kModel;
  if (c.n != s.robot.n) {
    s.robot.n = c.n;
    s.gains.K_phi = ControllerGains{}.K_phi;  // diag(10, 20, …, 20), paper eq. 15
  }
  if (!c.keep_failure) s.failures.clear();
  s.seed = c.seed;
  s.duration = duration;
  return s;
}

struct EkfPaired {
  Metrics exact;                // the closed loop with the exact filter
  std::vector<double> rms_phi;  // per shadow: RMS over the run and the joints of wrap(φ̂ − φ) [rad]
};

// The closed loop with the exact filter; each shadow gets the Simulation's (t, τ_prev, y) every step.
EkfPaired RunEkfPaired(const EkfCell& c, const std::vector<EkfFilterSetting>& shadows, double duration) {
  Scenario s = EkfCellScenario(c, duration);
  s.ekf.mean = MeanPropagation::kRk4;
  s.ekf.jacobian_every = 1;
  Simulation sim(s);
  std::vector<std::unique_ptr<SnakeEkf>> f;
  for (const EkfFilterSetting& fs : shadows) {
    EkfOptions o = s.ekf;
    o.mean = fs.mean;
    o.jacobian_every = fs.every;
    f.push_back(std::make_unique<SnakeEkf>(s.robot, s.controller_friction, o));
    f.back()->reset(sim.true_state());
  }
  MetricsAccumulator acc;
  EkfPaired out;
  out.rms_phi.assign(shadows.size(), 0.);
  Eigen::VectorXd tau_prev = Eigen::VectorXd::Zero(s.robot.n - 1);
  long count = 0;
  while (sim.time() < duration - 1e-9 && sim.step()) {
    const TraceRow& r = sim.last_row();
    acc.add(r);
    for (size_t k = 0; k < f.size(); ++k) {
      const State& e = f[k]->update(r.t, tau_prev, sim.last_measurement(), r.x);
      for (int i = 3; i < r.x.q.size(); ++i) out.rms_phi[k] += std::pow(WrapAngle(e.q(i) - r.x.q(i)), 2);
    }
    count += r.x.q.size() - 3;
    tau_prev = r.tau_cmd;
  }
  for (double& v : out.rms_phi) v = std::sqrt(v / static_cast<double>(count));
  out.exact = acc.finish(sim);
  return out;
}

// EkfShadows: the default, the exact filter itself (it must reproduce the closed loop's estimate: a check of
// the pairing), each approximation alone (the kept Jacobian with the RK4 mean; the Taylor mean relinearised
// every period), and a Jacobian kept for a whole second (which the 5 % bound must catch: the test can fail).
std::vector<EkfFilterSetting> EkfShadows() {
  const EkfOptions d;
  return {{"default", d.mean, d.jacobian_every},
          {"rk4/1", MeanPropagation::kRk4, 1},
          {"rk4/8", MeanPropagation::kRk4, 8},
          {"taylor2/1", MeanPropagation::kTaylor2, 1},
          {"taylor2/1000", MeanPropagation::kTaylor2, 1000}};
}

TEST(EkfAccuracy, DefaultWithinFivePercentOfTheExactFilter) {
  const std::vector<EkfCell> cells = {{"case3_right_turn", 15, true, 1}, {"case3_right_turn", 15, true, 2},
                                      {"case3_right_turn", 15, true, 3}, {"case3_right_turn", 20, true, 1},
                                      {"case3_sine", 20, false, 1},      {"case2_right_turn", 10, true, 1}};
  const std::vector<EkfFilterSetting> shadows = EkfShadows();
  const double T = 20.;
  int bad_misses = 0;
  for (const EkfCell& c : cells) {
    const EkfPaired p = RunEkfPaired(c, shadows, T);
    ASSERT_FALSE(p.exact.diverged) << c.scenario;
    const double exact = p.rms_phi[1];
    EXPECT_NEAR(exact, p.exact.get("rms_est_err_phi"), 1e-12)
        << "the shadow exact filter is the closed loop's";
    std::printf("[ ekf paired] %s n = %d%s seed %u: RMS phi error of the exact filter %.5f; ratios:",
                c.scenario, c.n, c.keep_failure ? "" : " (no failure)", c.seed, exact);
    for (size_t k = 0; k < shadows.size(); ++k)
      std::printf(" %s %.3f", shadows[k].label, p.rms_phi[k] / exact);
    std::printf("\n");
    EXPECT_LT(p.rms_phi[0], 1.05 * exact) << c.scenario << " n = " << c.n << " seed " << c.seed;
    if (p.rms_phi[4] > 1.05 * exact) ++bad_misses;
  }
  EXPECT_GE(bad_misses, 1) << "the bound must catch a Jacobian kept for a second";
}

// The paired experiment over the whole grid (n = 10, 15, 20; Cases 1, 2, 3 and Case 3 without its failure;
// both references; seeds 1-10; the scenarios' durations): a table for docs/reproduction/ekf_accuracy.md.
// Not in CI (about an hour on one core):
//   SNAKESIM_EKF_GRID_OUT=/tmp/paired.md build/tests/snakesim_tests --gtest_also_run_disabled_tests
//       --gtest_filter=EkfAccuracy.DISABLED_PairedGrid   (one command line)
// (SNAKESIM_EKF_GRID_SEEDS=k for seeds 1-k.)
TEST(EkfAccuracy, DISABLED_PairedGrid) {
  const char* out_path = std::getenv("SNAKESIM_EKF_GRID_OUT");
  const char* seeds_env = std::getenv("SNAKESIM_EKF_GRID_SEEDS");
  const unsigned seeds = seeds_env ? static_cast<unsigned>(std::atoi(seeds_env)) : 10u;
  const std::vector<EkfFilterSetting> shadows = EkfShadows();
  struct EkfGridCase {
    const char* label;
    const char* prefix;
    bool keep;
  };
  const EkfGridCase cases[] = {{"Case 1", "case1", true},
                               {"Case 2", "case2", true},
                               {"Case 3", "case3", true},
                               {"Case 3, no failure", "case3", false}};
  std::string table = "| n | case | reference | RMS φ̂ − φ, exact [rad] |";
  for (size_t k = 0; k < shadows.size(); ++k)
    if (k != 1) table += std::string(" ") + shadows[k].label + " / exact |";
  table += "\n|---|---|---|---|";
  for (size_t k = 0; k < shadows.size(); ++k)
    if (k != 1) table += "---|";
  table += "\n";
  std::vector<double> worst(shadows.size(), 0.), pooled(shadows.size(), 0.);
  int cells = 0;
  for (int n : {10, 15, 20})
    for (const EkfGridCase& cs : cases)
      for (const char* ref : {"right_turn", "sine"}) {
        const std::string name = std::string(cs.prefix) + "_" + ref;
        std::vector<double> sum(shadows.size(), 0.);
        for (unsigned seed = 1; seed <= seeds; ++seed) {
          EkfCell c{name.c_str(), n, cs.keep, seed};
          const double duration = LoadScenario(ResolveScenarioPath(name)).duration;
          const EkfPaired p = RunEkfPaired(c, shadows, duration);
          for (size_t k = 0; k < shadows.size(); ++k) sum[k] += p.rms_phi[k] / seeds;
        }
        std::string line = fmt::format("| {} | {} | {} | {:.5f} |", n, cs.label, ref, sum[1]);
        for (size_t k = 0; k < shadows.size(); ++k) {
          const double r = sum[k] / sum[1];
          pooled[k] += r;
          worst[k] = std::max(worst[k], r);
          if (k != 1) line += fmt::format(" {:.4f} |", r);
        }
        table += line + "\n";
        std::printf("%s\n", line.c_str());
        std::fflush(stdout);
        ++cells;
      }
  table += "\nMean over the cells of the ratio (worst cell):";
  for (size_t k = 0; k < shadows.size(); ++k)
    if (k != 1) table += fmt::format(" {} {:.4f} ({:.4f});", shadows[k].label, pooled[k] / cells, worst[k]);
  table += "\n";
  if (out_path) std::ofstream(out_path) << table;
  std::printf("%s", table.c_str());
}

}  // namespace
}  // namespace snakesim
