#include "bench/loop_bench.h"

#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <memory>

#include "io/scenario_file.h"
#include "sim/cost_descent_controller.h"
#include "sim/simulation.h"

namespace snakesim::bench {

namespace {

// A cost-descent scenario of n links on the sine reference (paper eq. 17), started on a serpenoid shape.
Scenario ScenarioOfSize(int n, PlantType plant) {
  Scenario s;
  s.name = fmt::format("bench_n{}", n);
  s.robot.n = n;
  s.plant.type = plant;
  s.controller = ControllerKind::kCostDescent;
  s.reference.kind = ReferenceKind::kSine;
  s.initial.theta_1 = M_PI + M_PI / 6.;
  s.initial.shape = InitialShape::kSerpenoid;
  return s;
}

// A state the closed loop actually visits: 1 s into the run.
std::unique_ptr<Simulation> WarmSimulation(const Scenario& s) {
  auto sim = std::make_unique<Simulation>(s);
  for (int k = 0; k < 1000 && sim->step(); ++k) {
  }
  return sim;
}

double RealTimeFactor(const std::string& scenario, double seconds, const BenchOptions& o) {
  Scenario s = LoadScenario(ResolveScenarioPath(scenario));
  std::vector<double> rtf;
  for (int r = 0; r < std::max(1, o.repeats / 2); ++r) {
    Simulation sim(s);
    const long steps = std::lround(seconds / s.control_dt());
    const auto t0 = std::chrono::steady_clock::now();
    while (sim.steps() < steps && sim.step()) {
    }
    rtf.push_back(sim.time() / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(rtf.begin(), rtf.end());
  return rtf[rtf.size() / 2];
}

}  // namespace

std::vector<Figure> LoopFigures(const BenchOptions& o) {
  std::vector<Figure> out;
  std::map<std::string, std::vector<std::pair<int, double>>> growth;
  auto add = [&](const std::string& part, int n, double us) {
    out.push_back({fmt::format("step_us.{}.n{}", part, n), us, "us"});
    growth[part].push_back({n, us});
  };
  for (int n : o.sizes) {
    const Scenario sb = ScenarioOfSize(n, PlantType::kBox2d), sm = ScenarioOfSize(n, PlantType::kModel);
    const std::unique_ptr<Simulation> warm = WarmSimulation(sb);
    const State x = warm->true_state();
    ActuatorCommand cmd;
    cmd.tau = warm->last_row().tau;
    {
      auto plant = MakePlant(sb.plant, sb.robot, sb.plant_friction);
      plant->reset(x);
      long k = 0;
      add("plant_box2d", n, MedianMicroseconds([&] {
            if (++k % 2000 == 0) plant->reset(x);
            plant->step(cmd, sb.plant.dt);
          }, o));
    }
    {
      auto plant = MakePlant(sm.plant, sm.robot, sm.plant_friction);
      plant->reset(x);
      long k = 0;
      add("plant_model", n, MedianMicroseconds([&] {
            if (++k % 2000 == 0) plant->reset(x);
            plant->step(cmd, sm.plant.dt);
          }, o));
    }
    {
      CostDescentController c(sb.robot, sb.controller_friction, sb.gains);
      const RefSample ref = warm->last_row().ref;
      const JointMask none(n - 1, false);
      double t = warm->time();
      add("controller", n, MedianMicroseconds([&] { c.compute(t += 1e-9, x, ref, none); }, o));
    }
    {
      Simulation sim(sb);
      add("loop_truth", n, MedianMicroseconds([&] {
            if (!sim.step() || sim.time() > 20.) sim.reset();
          }, o));
    }
  }
  for (const auto& [part, pts] : growth) out.push_back({"exponent." + part, GrowthExponent(pts), ""});
  out.push_back({"rtf_case1_truth", RealTimeFactor("case1_right_turn_truth", 20., o), "x", 150., true});
  return out;
}

}  // namespace snakesim::bench
