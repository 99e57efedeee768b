// `snakesim soak [--sim-hours H] [--seed S] [--scenario NAME] [--estimator ekf|truth] [--event-period S]`:
// hours of a live session without a person (session/soak.h): the cost-descent controller on the Box2D
// plant (the EKF by default) while random requests arrive every few simulated seconds through the same
// Session and loop as the window's. Reports steps, events, tracking error, wall time and resident memory.
// Exit codes: 0 fine; 3 the run diverged or a value was non-finite; 4 peak memory grew by more than 5% once
// the plots' history was full.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>

#include "app/commands.h"
#include "io/scenario_file.h"
#include "session/history.h"
#include "session/soak.h"

namespace snakesim::app {

namespace {

struct SoakArgs {
  SoakOptions options;
  std::string scenario = "paper/case3_right_turn";  // EKF, noise, Table II world (paper Case 3)
  std::string estimator = "ekf";
};

std::string Mb(const Memory& m) {
  return fmt::format("peak {:.1f} MB, current {:.1f} MB", m.hwm_kb / 1024., m.rss_kb / 1024.);
}

int DoSoak(const SoakArgs& a) {
  Scenario s = LoadScenario(ResolveScenarioPath(a.scenario));
  s.plant.type = PlantType::kBox2d;
  if (s.controller != ControllerKind::kCostDescent)
    throw InputError(s.source + ": soak needs controller.type = cost_descent");
  s.estimator = a.estimator == "ekf" ? EstimatorKind::kEkf : EstimatorKind::kTruth;
  s.failures.clear();  // the soak fails joints itself
  s.duration = a.options.sim_hours * 3600.;
  const std::string err = ValidateScenario(s);
  if (!err.empty()) throw InputError(s.source + " (for the soak): " + err);

  const SoakOptions& o = a.options;
  std::cout << fmt::format("snakesim soak: {} h simulated of {} (n = {}, box2d, cost_descent, {} estimator)",
                           o.sim_hours, s.name, s.robot.n, a.estimator)
            << fmt::format(", a request every ~{} s through a Session, seed {}\n", o.event_period, o.seed);
  const SoakReport r = RunSoak(s, o, [](const SoakReport& p) {
    std::cerr << fmt::format("  t = {:.0f} s: {} steps, {:.0f} s wall, {}\n", p.sim_seconds, p.steps,
                             p.wall_seconds, Mb(ReadMemory()));
  });
  std::cout << fmt::format(
      "simulated {:.1f} s in {} control steps ({} plant steps, {} frames), {:.1f} s wall ({:.1f}x real "
      "time)\n",
      r.sim_seconds, r.steps, r.plant_steps, r.frames, r.wall_seconds,
      r.wall_seconds > 0. ? r.sim_seconds / r.wall_seconds : 0.);
  std::cout << fmt::format(
      "requests: {} joint failures, {} repairs, {} scheduled repairs, {} gain changes, {} operator commands, "
      "{} steering targets, {} scripted references\n",
      r.failures, r.repairs, r.scheduled, r.gain_changes, r.operator_changes, r.target_changes,
      r.scripted_changes);
  std::cout << fmt::format("head position error: max {:.3f} m, mean {:.4f} m; {} trace rows spooled\n",
                           r.max_err_pos, r.mean_err_pos, r.spool_rows);
  std::cout << "memory at the start: " << Mb(r.at_start) << "\n";
  std::cout << "memory after the first simulated minute: "
            << (r.after_minute.read() ? Mb(r.after_minute) : "(run shorter than a minute)") << "\n";
  const double fill = History{}.capacity * History{}.sample_period;
  std::cout << "memory when the plots' history was first full: "
            << (r.history_full.read()
                    ? fmt::format("{} (t = {:.0f} s)", Mb(r.history_full), r.history_full_at)
                    : fmt::format("(not reached: it fills at t ≈ {:.0f} s)", fill))
            << "\n";
  std::cout << "memory at the end: " << Mb(r.at_end) << "\n";
  std::cout << fmt::format("non-finite values: {}\n", r.non_finite);
  if (r.diverged || r.non_finite > 0) {
    std::cout << "SOAK FAILED: " << (r.diverged ? r.divergence : "non-finite value in the loop") << "\n";
    return 3;
  }
  // Until the history is full the session's memory grows by design (it is bounded by its capacity); after
  // that nothing may grow.
  if (r.history_full.read()) {
    const double growth =
        static_cast<double>(r.at_end.hwm_kb - r.history_full.hwm_kb) / r.history_full.hwm_kb;
    const double rss_growth =
        static_cast<double>(r.at_end.rss_kb - r.history_full.rss_kb) / r.history_full.rss_kb;
    std::cout << fmt::format("peak memory growth after the history was full: {:+.2f}% (current: {:+.2f}%)\n",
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
      "soak", "Hours of a live session with random joint failures, gain and reference changes as requests");
  c->add_option("--sim-hours", args->options.sim_hours, "Simulated hours")
      ->check(FiniteNumber() & CLI::Range(1e-4, 1e3))
      ->capture_default_str();
  c->add_option("--seed", args->options.seed, "Seed of the event sequence")->capture_default_str();
  c->add_option("--scenario", args->scenario, "Scenario to start from (cost_descent)")->capture_default_str();
  c->add_option("--estimator", args->estimator, "What the controller sees")
      ->check(CLI::IsMember({"ekf", "truth"}))
      ->capture_default_str();
  c->add_option("--event-period", args->options.event_period, "Mean simulated time between events [s]")
      ->check(FiniteNumber() & CLI::Range(0.1, 3600.))
      ->capture_default_str();
  return [c, args]() -> int { return c->parsed() ? DoSoak(*args) : -1; };
}

}  // namespace snakesim::app
