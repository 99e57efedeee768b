// Extreme settings (issue 7): gains 0 or 1e6, n = 2 or 100, plant step 1e-5 or 0.05 s, every joint failed,
// huge initial velocities. Each either runs — ending finite, or stopped by the divergence check with a
// message — or is refused with an InputError naming the key; none crashes. A diverging headless run stops
// with "diverged": true and its time in metrics.json and keeps every row before it in trace.csv (the exit
// codes of `snakesim run` are in tests/cli/test_run.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "batch/run.h"
#include "io/scenario_file.h"
#include "sim/simulation.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Diverging;
using test::Doc;
using test::TempDir;

using nlohmann::json;

std::string Refusal(const json& doc) {
  try {
    ParseScenario(doc, "extreme.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct Outcome {
  bool diverged = false;
  std::string message;
  long steps = 0;
};

// Runs to the scenario's duration; the run must end finite, or diverged with a message and no step after.
Outcome RunClean(Simulation& sim, const std::string& what) {
  Outcome o;
  const double t_end = sim.scenario().duration - 0.5 * sim.scenario().plant.dt;
  while (sim.time() < t_end)
    if (!sim.step()) break;
  o.diverged = sim.diverged();
  o.message = sim.divergence_message();
  o.steps = sim.steps();
  if (o.diverged) {
    EXPECT_FALSE(o.message.empty()) << what;
    EXPECT_NE(o.message.find(" at t = "), std::string::npos) << what << ": " << o.message;
    EXPECT_FALSE(sim.step()) << what << ": a diverged run must not step on";
    EXPECT_EQ(sim.steps(), o.steps) << what;
  } else {
    EXPECT_TRUE(sim.true_state().q.allFinite() && sim.true_state().qd.allFinite()) << what;
    EXPECT_GE(sim.time(), t_end) << what;
  }
  std::cout << what << ": " << (o.diverged ? "diverged: " + o.message : "ran") << " (" << o.steps
            << " control steps)\n";
  return o;
}

Outcome RunClean(const json& doc, const std::string& what) {
  Simulation sim(ParseScenario(doc, "extreme.json"));
  return RunClean(sim, what);
}

TEST(Extremes, GainsZeroAndHuge) {
  for (const std::string plant : {"box2d", "model"}) {
    for (double k : {0., 1e6}) {
      json d = Doc(10, plant, 1e-3, 0.5);
      d["controller"]["gains"] = {
          {"K_w1", {k, k, k}}, {"K_w2", {k, k, k}}, {"K_phi", std::vector<double>(9, k)}};
      const Outcome o = RunClean(d, plant + (k == 0. ? " gains 0" : " gains 1e6"));
      if (k == 0.) {
        EXPECT_FALSE(o.diverged) << "with V = 0 the controller only cancels the drift (tau = -B+ f)";
      }
    }
    // The same from the app: new gains between steps.
    Simulation sim(ParseScenario(Doc(10, plant, 1e-3, 0.6), "extreme.json"));
    for (int i = 0; i < 200; ++i) sim.step();
    ControllerGains g = *sim.controller().gains();
    g.K_w1.setConstant(1e6);
    g.K_w2.setConstant(1e6);
    g.K_phi = Eigen::VectorXd::Constant(9, 1e6);
    sim.controller().set_gains(g);
    for (int i = 0; i < 200 && sim.step(); ++i) {
    }
    g.K_w1.setZero();
    g.K_w2.setZero();
    g.K_phi.setZero();
    sim.controller().set_gains(g);
    RunClean(sim, plant + " gains set live to 1e6, then 0");
  }
  json neg = Doc(10, "box2d", 1e-3, 0.1);
  neg["controller"]["gains"] = {{"K_w2", {-1., 1., 1.}}};
  EXPECT_NE(Refusal(neg).find("controller.gains.K_w2[0] = -1"), std::string::npos) << Refusal(neg);
}

TEST(Extremes, TwoAndOneHundredLinks) {
  for (const std::string plant : {"box2d", "model"}) {
    EXPECT_FALSE(RunClean(Doc(2, plant, 1e-3, 0.5), plant + " n = 2").diverged);
    json gait = Doc(2, plant, 1e-3, 0.5);
    gait["controller"] = {{"type", "gait"}};
    EXPECT_FALSE(RunClean(gait, plant + " n = 2, gait").diverged);
  }
  EXPECT_FALSE(RunClean(Doc(100, "box2d", 1e-3, 0.05), "box2d n = 100").diverged);
  EXPECT_FALSE(RunClean(Doc(100, "model", 1e-3, 0.02), "model n = 100").diverged);
  EXPECT_NE(Refusal(Doc(1, "box2d", 1e-3, 1.)).find("robot.n = 1"), std::string::npos);
  EXPECT_NE(Refusal(Doc(1001, "box2d", 1e-3, 1.)).find("robot.n = 1001"), std::string::npos);
}

TEST(Extremes, PlantStepsFromTenMicrosecondsToFiftyMilliseconds) {
  for (const std::string plant : {"box2d", "model"}) {
    EXPECT_FALSE(RunClean(Doc(10, plant, 1e-5, 0.01), plant + " dt = 1e-5").diverged);
    RunClean(Doc(10, plant, 0.05, 2.), plant + " dt = 0.05");  // may diverge (explicit steps), never crash
    json held = Doc(10, plant, 1e-5, 0.02);                    // torque held over 1000 plant steps
    held["controller"]["period"] = 0.01;
    RunClean(held, plant + " dt = 1e-5, control period 0.01");
  }
  EXPECT_NE(Refusal(Doc(10, "box2d", 1e-7, 1.)).find("plant.dt = 1e-07"), std::string::npos);
  EXPECT_NE(Refusal(Doc(10, "box2d", 0.2, 1.)).find("plant.dt = 0.2"), std::string::npos);
  json odd = Doc(10, "box2d", 1e-3, 1.);
  odd["controller"]["period"] = 0.0015;
  EXPECT_NE(Refusal(odd).find("whole multiple of plant.dt = 0.001"), std::string::npos) << Refusal(odd);
}

TEST(Extremes, EveryJointFailed) {
  for (const std::string plant : {"box2d", "model"}) {
    for (const std::string controller : {"cost_descent", "gait"}) {
      json d = Doc(10, plant, 1e-3, 0.3);
      d["controller"] = {{"type", controller}};
      d["failures"] = json::array();
      for (int j = 1; j <= 9; ++j) d["failures"].push_back({{"joint", j}, {"at", 0.1}});
      Simulation sim(ParseScenario(d, "extreme.json"));
      const Outcome o = RunClean(sim, plant + " " + controller + ", every joint failed at 0.1 s");
      EXPECT_FALSE(o.diverged);
      EXPECT_EQ(sim.last_row().tau_cmd.cwiseAbs().maxCoeff(), 0.) << "failed joints are passive";
    }
    // And from the app, one joint at a time and back.
    Simulation sim(ParseScenario(Doc(10, plant, 1e-3, 0.4), "extreme.json"));
    for (int j = 0; j < 9; ++j) sim.set_joint_failed(j, true);
    sim.set_joint_failed(-1, true);  // out of range: ignored
    sim.set_joint_failed(9, true);
    for (int i = 0; i < 200; ++i) sim.step();
    for (int j = 0; j < 9; ++j) sim.set_joint_failed(j, false);
    EXPECT_FALSE(RunClean(sim, plant + " every joint failed live, then repaired").diverged);
  }
}

TEST(Extremes, HugeInitialVelocitiesRunOrStopAsDiverged) {
  for (const std::string plant : {"box2d", "model"}) {
    for (double v : {10., 1e6}) {
      Simulation sim(ParseScenario(Doc(10, plant, 1e-3, 0.5), "extreme.json"));
      State x = InitialStateOf(sim.scenario());
      for (Eigen::Index i = 0; i < x.qd.size(); ++i) x.qd(i) = (i % 2 ? -v : v);
      sim.plant().reset(x);  // the plant starts moving; the loop reads it after the first step
      const Outcome o = RunClean(sim, plant + (v > 1e3 ? " initial |q_dot| = 1e6" : " initial |q_dot| = 10"));
      if (v > 1e3) {
        EXPECT_TRUE(o.diverged) << "an exploding state must stop the run";
      }
    }
  }
}

// Box2D caps each body's motion per step, so its explosions stay finite (links spinning at ~π/dt); the
// velocity limit scaled to the step and the joint-winding limit must still call them divergence.
TEST(Extremes, SaturatedBox2dExplosionIsDivergence) {
  Simulation sim(ParseScenario(Diverging("box2d", 3000.), "diverging.json"));
  const Outcome o = RunClean(sim, "box2d K_w1 = 3000, dt = 0.01");
  EXPECT_TRUE(o.diverged);
  EXPECT_NE(o.message.find("exploding"), std::string::npos) << o.message;
}

TEST(Extremes, DivergedRunKeepsRowsBeforeAndSaysWhenInMetrics) {
  const Scenario s = ParseScenario(Diverging(), "diverging.json");
  RunOptions o;
  o.out_dir = TempDir("diverged");
  const RunResult r = RunScenario(s, o);
  ASSERT_TRUE(r.metrics.diverged) << "the scenario was chosen to diverge";
  const double t_div = r.metrics.get("diverged_at");
  EXPECT_GT(t_div, 0.);
  EXPECT_LT(t_div, s.duration);
  EXPECT_NE(r.metrics.divergence.find("at t = "), std::string::npos) << r.metrics.divergence;
  // metrics.json
  std::ifstream mj(r.metrics_path);
  const json m = json::parse(mj);
  EXPECT_EQ(m.at("diverged"), true);
  EXPECT_DOUBLE_EQ(m.at("diverged_at").get<double>(), t_div);
  EXPECT_EQ(m.at("divergence").get<std::string>(), r.metrics.divergence);
  // trace.csv: every control step taken, all finite, all before the divergence.
  std::ifstream in(r.trace_path);
  std::string line;
  std::getline(in, line);
  long rows = 0;
  double last_t = -1.;
  while (std::getline(in, line)) {
    ++rows;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) EXPECT_TRUE(std::isfinite(std::stod(cell))) << line.substr(0, 200);
    last_t = std::stod(line.substr(0, line.find(',')));
  }
  EXPECT_GT(rows, 10) << "the scenario was chosen to track for a while first";
  EXPECT_EQ(rows, static_cast<long>(r.metrics.get("control_steps")));
  EXPECT_LT(last_t, t_div);
  std::cout << "diverged run: " << rows << " rows kept, last at t = " << last_t << " s; "
            << r.metrics.divergence << "\n";
}

}  // namespace
}  // namespace snakesim
