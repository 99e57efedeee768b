// `snakesim soak [--sim-hours H] [--seed S] [--scenario NAME] [--estimator ekf|truth] [--event-period S]`:
// hours of simulated closed loop (cost-descent controller on the Box2D plant, the EKF by default) while
// random events arrive every few simulated seconds: a joint fails or is repaired
// (Simulation::set_joint_failed), the gains change (the scenario's, each scaled by a factor in [1/2, 2]),
// or the reference changes (operator commands, circle, sine, straight line or right turn, restarted at
// the head). Nothing is kept per step: no trace, O(1) memory. Reports steps, events, tracking error, wall
// time and resident memory (VmHWM, VmRSS from /proc/self/status) at the start, after the first simulated
// minute and at the end. Exit codes: 0 fine; 3 the run diverged or a value was non-finite; 4 peak memory grew
// by more than 5% after the first minute.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <string>

#include "app/commands.h"
#include "io/scenario_file.h"
#include "session/anchored_reference.h"
#include "sim/operator_reference.h"
#include "sim/references.h"
#include "sim/simulation.h"

namespace snakesim::app {

namespace {

struct SoakArgs {
  double sim_hours = 1.;
  unsigned seed = 1;
  std::string scenario = "paper/case3_right_turn";  // EKF, noise, Table II world (paper Case 3)
  std::string estimator = "ekf";
  double event_period = 5.;  // mean simulated time between events [s]
};

struct Memory {
  long hwm_kb = -1, rss_kb = -1;  // peak and current resident set
};

Memory ReadMemory() {
  Memory m;
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {  // "VmHWM:\t   12345 kB"
    if (line.rfind("VmHWM:", 0) == 0) m.hwm_kb = std::atol(line.c_str() + 6);
    if (line.rfind("VmRSS:", 0) == 0) m.rss_kb = std::atol(line.c_str() + 6);
  }
  return m;
}

std::string Mb(const Memory& m) {
  return fmt::format("peak {:.1f} MB, current {:.1f} MB", m.hwm_kb / 1024., m.rss_kb / 1024.);
}

// Uniform in [lo, hi) from the raw generator (portable across standard libraries).
double Uniform(std::mt19937_64& g, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(g() >> 11) * 0x1.0p-53;
}

class Events {
 public:
  Events(Simulation& sim, unsigned seed) : sim_(sim), rng_(seed), base_(sim.scenario().gains) {
    base_.K_phi = base_.K_phi_for(sim.scenario().robot.n);
    base_.period = sim.scenario().control_period;
  }

  // One random event at the current time.
  void fire() {
    const double u = Uniform(rng_, 0., 1.);
    if (u < 0.4)
      toggle_joint();
    else if (u < 0.7)
      change_gains();
    else
      change_reference();
  }

  long failures = 0, repairs = 0, gain_changes = 0, reference_changes = 0;

 private:
  // Fail a random working joint, or repair a failed one; at most a third of the joints down at once.
  void toggle_joint() {
    const JointMask& f = sim_.failed();
    const int joints = static_cast<int>(f.size());
    int down = 0;
    for (bool b : f) down += b ? 1 : 0;
    const bool fail = down == 0 || (down < std::max(1, joints / 3) && Uniform(rng_, 0., 1.) < 0.5);
    std::vector<int> pick;
    for (int i = 0; i < joints; ++i)
      if (f[i] != fail) pick.push_back(i);
    if (pick.empty()) return;
    sim_.set_joint_failed(pick[static_cast<size_t>(rng_() % pick.size())], fail);
    ++(fail ? failures : repairs);
  }

  void change_gains() {
    ControllerGains g = base_;
    const auto scale = [this](double k) { return k * std::exp2(Uniform(rng_, -1., 1.)); };
    for (int i = 0; i < 3; ++i) g.K_w1(i) = scale(g.K_w1(i)), g.K_w2(i) = scale(g.K_w2(i));
    for (Eigen::Index i = 0; i < g.K_phi.size(); ++i) g.K_phi(i) = scale(g.K_phi(i));
    sim_.set_gains(g);  // not controller().set_gains(): this keeps the control period
    ++gain_changes;
  }

  // A new reference starting at the head's position with the current reference heading (continuous).
  void change_reference() {
    const double t = sim_.time();
    const Eigen::Vector3d here(sim_.true_state().q(0), sim_.true_state().q(1),
                               sim_.reference().sample(t).w(2));
    const double speed = Uniform(rng_, 0.04, 0.1);
    std::unique_ptr<Reference> inner;
    switch (rng_() % 5) {
      case 0: {
        auto op = std::make_unique<OperatorReference>(here, t);
        op->set_command(OperatorCommand{speed, Uniform(rng_, -0.1, 0.1)});
        sim_.set_reference(std::move(op));
        ++reference_changes;
        return;
      }
      case 1:
        inner = std::make_unique<CircleReference>(Eigen::Vector2d::Zero(), 0., Uniform(rng_, 0.5, 3.), speed,
                                                  rng_() % 2 ? 1 : -1);
        break;
      case 2:
        inner = std::make_unique<SineReference>(Eigen::Vector2d::Zero(), Uniform(rng_, 0.03, 0.06));
        break;
      case 3:
        inner = std::make_unique<StraightReference>(Eigen::Vector2d::Zero(), 0., speed);
        break;
      default:
        inner = std::make_unique<RightTurnReference>(Eigen::Vector2d::Zero(), speed, Uniform(rng_, 3., 15.));
    }
    sim_.set_reference(std::make_unique<AnchoredReference>(std::move(inner), here, t));
    ++reference_changes;
  }

  Simulation& sim_;
  std::mt19937_64 rng_;
  ControllerGains base_;
};

bool Finite(const TraceRow& r) {
  return r.x.q.allFinite() && r.x.qd.allFinite() && r.estimate.q.allFinite() && r.estimate.qd.allFinite() &&
         r.tau.allFinite() && r.ref.w.allFinite();
}

int DoSoak(const SoakArgs& a) {
  Scenario s = LoadScenario(ResolveScenarioPath(a.scenario));
  s.plant.type = PlantType::kBox2d;
  if (s.controller != ControllerKind::kCostDescent)
    throw InputError(s.source + ": soak needs controller.type = cost_descent");
  s.estimator = a.estimator == "ekf" ? EstimatorKind::kEkf : EstimatorKind::kTruth;
  s.failures.clear();  // the soak fails joints itself
  s.duration = a.sim_hours * 3600.;
  const std::string err = ValidateScenario(s);
  if (!err.empty()) throw InputError(s.source + " (for the soak): " + err);

  const Memory at_start = ReadMemory();
  Simulation sim(s);
  Events events(sim, a.seed);
  std::mt19937_64 timing(a.seed ^ 0x5eedULL);
  std::cout << fmt::format("snakesim soak: {} h simulated of {} (n = {}, box2d, cost_descent, {} estimator)",
                           a.sim_hours, s.name, s.robot.n, sim.estimator().name())
            << fmt::format(", an event every ~{} s, seed {}\n", a.event_period, a.seed);
  const auto wall0 = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  const double t_end = s.duration - 0.5 * s.plant.dt;
  double next_event = a.event_period * Uniform(timing, 0.5, 1.5), next_report = 600.;
  Memory after_minute;
  long non_finite = 0;
  double max_err = 0., sum_err = 0.;
  while (sim.time() < t_end) {
    if (!sim.step()) break;
    const TraceRow& r = sim.last_row();
    if (!Finite(r)) {
      ++non_finite;
      break;
    }
    const double e = std::hypot(r.x.q(0) - r.ref.w(0), r.x.q(1) - r.ref.w(1));
    max_err = std::max(max_err, e);
    sum_err += e;
    if (after_minute.hwm_kb < 0 && sim.time() >= 60.) after_minute = ReadMemory();
    if (sim.time() >= next_event) {
      events.fire();
      next_event += a.event_period * Uniform(timing, 0.5, 1.5);
    }
    if (sim.time() >= next_report) {
      std::cerr << fmt::format("  t = {:.0f} s: {} steps, {:.0f} s wall, {}\n", sim.time(), sim.steps(),
                               wall(), Mb(ReadMemory()));
      next_report += 600.;
    }
  }
  const Memory end = ReadMemory();
  const double w = wall();
  std::cout << fmt::format(
      "simulated {:.1f} s in {} control steps ({} plant steps), {:.1f} s wall ({:.1f}x real time)\n",
      sim.time(), sim.steps(), sim.steps() * sim.substeps(), w, w > 0. ? sim.time() / w : 0.);
  std::cout << fmt::format("events: {} joint failures, {} repairs, {} gain changes, {} reference changes\n",
                           events.failures, events.repairs, events.gain_changes, events.reference_changes);
  std::cout << fmt::format("head position error: max {:.3f} m, mean {:.4f} m\n", max_err,
                           sim.steps() > 0 ? sum_err / sim.steps() : 0.);
  std::cout << "memory at the start: " << Mb(at_start) << "\n";
  std::cout << "memory after the first simulated minute: "
            << (after_minute.hwm_kb < 0 ? "(run shorter than a minute)" : Mb(after_minute)) << "\n";
  std::cout << "memory at the end: " << Mb(end) << "\n";
  std::cout << fmt::format("non-finite values: {}\n", non_finite);
  if (sim.diverged() || non_finite > 0) {
    std::cout << "SOAK FAILED: "
              << (sim.diverged() ? sim.divergence_message() : "non-finite value in the loop") << "\n";
    return 3;
  }
  if (after_minute.hwm_kb > 0) {
    const double growth = static_cast<double>(end.hwm_kb - after_minute.hwm_kb) / after_minute.hwm_kb;
    const double rss_growth = static_cast<double>(end.rss_kb - after_minute.rss_kb) / after_minute.rss_kb;
    std::cout << fmt::format("peak memory growth after the first minute: {:+.2f}% (current: {:+.2f}%)\n",
                             100. * growth, 100. * rss_growth);
    if (growth > 0.05) {
      std::cout << "SOAK FAILED: memory grew by more than 5%\n";
      return 4;
    }
  }
  std::cout << "soak passed\n";
  return 0;
}

}  // namespace

Action AddSoakCommand(CLI::App& app) {
  auto args = std::make_shared<SoakArgs>();
  CLI::App* c = app.add_subcommand(
      "soak", "Hours of simulated closed loop with random joint failures, gain and reference changes");
  c->add_option("--sim-hours", args->sim_hours, "Simulated hours")
      ->check(FiniteNumber() & CLI::Range(1e-4, 1e3))
      ->capture_default_str();
  c->add_option("--seed", args->seed, "Seed of the event sequence")->capture_default_str();
  c->add_option("--scenario", args->scenario, "Scenario to start from (cost_descent)")->capture_default_str();
  c->add_option("--estimator", args->estimator, "What the controller sees")
      ->check(CLI::IsMember({"ekf", "truth"}))
      ->capture_default_str();
  c->add_option("--event-period", args->event_period, "Mean simulated time between events [s]")
      ->check(FiniteNumber() & CLI::Range(0.1, 3600.))
      ->capture_default_str();
  return [c, args]() -> int { return c->parsed() ? DoSoak(*args) : -1; };
}

}  // namespace snakesim::app
