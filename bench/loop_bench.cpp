#include "bench/loop_bench.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "io/scenario_file.h"
#include "sim/cost_descent_controller.h"
#include "sim/ekf.h"
#include "sim/factories.h"
#include "sim/simulation.h"

namespace snakesim::bench {

namespace {

// A cost-descent scenario of n links on the sine reference (paper eq. 17), started on a serpenoid shape;
// plant and control step 1 ms. The paper's setting, as its scenarios and the atlas run it: no contacts
// between links (plant.box2d.self_collision false; on, the Box2D step at n = 10 costs 13k instructions more,
// a third).
Scenario ScenarioOfSize(int n, PlantType plant, bool ekf) {
  Scenario s;
  s.name = fmt::format("bench_n{}", n);
  s.robot.n = n;
  s.plant.type = plant;
  s.plant.box2d.self_collision = false;
  s.controller = ControllerKind::kCostDescent;
  s.reference.kind = ReferenceKind::kSine;
  s.initial.theta_1 = M_PI + M_PI / 6.;
  s.initial.shape = InitialShape::kSerpenoid;
  if (ekf) {  // paper Sec. V
    s.estimator = EstimatorKind::kEkf;
    s.noise.torque_sigma = 1e-3;
    s.noise.measurement_sigma = 1e-2;
  }
  return s;
}

// A state the closed loop actually visits: 1 s into the run.
std::unique_ptr<Simulation> WarmSimulation(const Scenario& s) {
  auto sim = std::make_unique<Simulation>(s);
  for (int k = 0; k < 1000 && sim->step(); ++k) {
  }
  return sim;
}

// Simulated seconds per CPU second of a whole scenario run (median over repeats), with the residual fault
// detector when `residual` (issue 23).
double RealTimeFactor(const std::string& scenario, const BenchOptions& o, bool residual = false) {
  Scenario s = LoadScenario(ResolveScenarioPath(scenario));
  if (residual) s.diagnosis.detector = DetectorKind::kResidual;
  std::vector<double> rtf;
  for (int r = 0; r < std::max(1, o.repeats / 2); ++r) {
    Simulation sim(s);
    const long steps = std::lround(o.rtf_seconds / s.control_dt());
    const double t0 = ThreadSeconds();
    while (sim.steps() < steps && sim.step()) {
    }
    rtf.push_back(sim.time() / (ThreadSeconds() - t0));
  }
  std::sort(rtf.begin(), rtf.end());
  return rtf[rtf.size() / 2];
}

// One closed-loop control step, restarting the run every 20 simulated seconds or when it diverges.
double LoopMicroseconds(const Scenario& s, const BenchOptions& o) {
  Simulation sim(s);
  return MedianMicroseconds(
      [&] {
        if (!sim.step() || sim.time() > 20.) sim.reset();
      },
      o);
}

// One plant step of s's plant from x under cmd, the plant reset to x every 2000 steps.
double PlantMicroseconds(const Scenario& s, const State& x, const ActuatorCommand& cmd,
                         const BenchOptions& o) {
  auto plant = MakePlant(s.plant, s.robot, s.plant_friction);
  plant->reset(x);
  long k = 0;
  return MedianMicroseconds(
      [&] {
        if (++k % 2000 == 0) plant->reset(x);
        plant->step(cmd, s.plant.dt);
      },
      o);
}

// One cost-descent control step at the warm run's state and reference, no joint failed.
double ControllerMicroseconds(const Scenario& s, const Simulation& warm, const BenchOptions& o) {
  const int n = s.robot.n;
  CostDescentController c(s.robot, s.controller_friction, s.gains);
  const State x = warm.true_state();
  const RefSample ref = warm.last_row().ref;
  const KnownFaults none = KnownFaults::FreeJoints(JointMask(n - 1, false));
  double t = warm.time();
  return MedianMicroseconds([&] { c.compute(t += 1e-9, x, ref, none); }, o);
}

// One EKF update. The filter follows a measurement a little off the state (a fixed draw of the paper's
// noise), so that the correction has work to do; restarted every 2 simulated seconds so that it stays near x.
double EkfMicroseconds(const Scenario& s, const State& x, const Eigen::VectorXd& tau, const BenchOptions& o) {
  const int n = s.robot.n;
  SnakeEkf ekf(s.robot, s.controller_friction, EkfOptions{});
  Measurement y;
  y.q = x.q;
  for (Eigen::Index i = 0; i < y.q.size(); ++i) y.q(i) += 1e-2 * std::sin(1. + 7. * i);
  y.known.sensor_dropped.assign(n - 1, false);
  ekf.reset(x);
  long k = 0;
  double t = 0.;
  return MedianMicroseconds(
      [&] {
        if (++k % 2000 == 0) {
          ekf.reset(x);
          t = 0.;
        }
        ekf.update(t += 1e-3, tau, y, x);
      },
      o);
}

}  // namespace

std::vector<Figure> LoopFigures(const BenchOptions& o) {
  std::vector<Figure> out;
  std::map<std::string, std::vector<std::pair<int, double>>> growth;
  auto add = [&](const std::string& part, int n, double us, double target = 0.) {
    out.push_back(MakeFigure(fmt::format("step_us.{}.n{}", part, n), us, "us", target));
    growth[part].push_back({n, us});
  };
  for (int n : o.sizes) {
    const Scenario sb = ScenarioOfSize(n, PlantType::kBox2d, false);
    const Scenario sm = ScenarioOfSize(n, PlantType::kModel, false);
    const std::unique_ptr<Simulation> warm = WarmSimulation(sb);
    const State x = warm->true_state();
    ActuatorCommand cmd;
    cmd.tau = warm->last_row().tau;
    add("plant_box2d", n, PlantMicroseconds(sb, x, cmd, o));
    add("plant_model", n, PlantMicroseconds(sm, x, cmd, o));
    add("controller", n, ControllerMicroseconds(sb, *warm, o));
    add("ekf", n, EkfMicroseconds(sb, x, cmd.tau, o));
    add("loop_truth", n, LoopMicroseconds(sb, o), n == 100 ? 1000. : 0.);
    add("loop_ekf", n, LoopMicroseconds(ScenarioOfSize(n, PlantType::kBox2d, true), o),
        n == 20   ? 500.
        : n == 10 ? 15.
                  : 0.);
    // The same loop with the residual fault detector (sim/diagnosis.h) following the EKF (issue 23).
    Scenario sd = ScenarioOfSize(n, PlantType::kBox2d, true);
    sd.diagnosis.detector = DetectorKind::kResidual;
    add("loop_ekf_diagnosis", n, LoopMicroseconds(sd, o), n == 10 ? 120. : 0.);
  }
  // The paper's right turn with the true state at n = 100 on Box2D (Table I links, the default K_φ): the real
  // closed loop of docs/model.md "Long bodies on Box2D", Box2dSolverRule's 8 world steps per plant step.
  if (std::find(o.sizes.begin(), o.sizes.end(), 100) != o.sizes.end()) {
    Scenario s = LoadScenario(ResolveScenarioPath("case1_right_turn_truth"));
    s.robot.n = 100;
    s.gains.K_phi = ControllerGains{}.K_phi;
    s.plant.type = PlantType::kBox2d;
    out.push_back(MakeFigure("step_us.loop_truth_box2d_turn.n100", LoopMicroseconds(s, o), "us", 1000.));
  }
  for (const auto& [part, pts] : growth)
    if (pts.size() >= 2) out.push_back(MakeFigure("exponent." + part, GrowthExponent(pts), ""));
  out.push_back(MakeFigure("rtf_case1_truth", RealTimeFactor("case1_right_turn_truth", o), "x", 150., true));
  out.push_back(MakeFigure("rtf_case3_ekf", RealTimeFactor("case3_right_turn", o), "x", 40., true));
  out.push_back(
      MakeFigure("rtf_case3_diagnosis", RealTimeFactor("case3_right_turn", o, true), "x", 20., true));
  return out;
}

}  // namespace snakesim::bench
