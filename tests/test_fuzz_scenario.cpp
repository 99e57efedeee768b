// Fuzz test of the scenario parser (issue 7, "bad input"): a generated corpus of mutated scenario documents,
// built deterministically from every shipped file under assets/scenarios/. Each mutant must either be
// accepted — and then describe a valid scenario, and (for a sample) run a short closed loop without any
// exception — or be rejected with an InputError that names the file. Nothing else may escape: no other
// exception, no crash, no hang (every document is timed).
//
// Mutations: on the parsed document (values of the wrong type, negative, zero, huge, denormal, NaN-ish
// strings, non-finite doubles, empty and oversized arrays, deep nesting; deleted, renamed, misspelt, moved
// and added keys), and on the raw text (truncation, flipped and overwritten bytes, deleted and duplicated
// ranges and lines — duplicate keys —, inserted tokens, deep brackets). Half the document mutants go
// through a file (LoadScenario, as the executables read them), half straight to ParseScenario so that values
// JSON text cannot hold (NaN, ∞) reach the reader too.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "io/scenario_file.h"
#include "sim/simulation.h"
#include "tests/scenario_mutations.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Slurp;

using nlohmann::json;
using namespace fuzz;
namespace fs = std::filesystem;

constexpr long kMutants = 10500;  // spread evenly over the shipped files
constexpr uint64_t kSeed = 20240507;

// What an accepted scenario must satisfy beyond ValidateScenario: everything finite and in range, so that
// no accepted file can hand the simulation a value it cannot use.
std::string Invalid(const Scenario& s) {
  std::ostringstream e;
  const auto finite = [&](double v, const char* what) {
    if (!std::isfinite(v)) e << what << " = " << v << " is not finite; ";
  };
  const std::string v = ValidateScenario(s);
  if (!v.empty()) e << "ValidateScenario: " << v << "; ";
  if (s.robot.n < 2 || s.robot.n > 1000) e << "n = " << s.robot.n << "; ";
  for (double x : {s.robot.l, s.robot.m, s.robot.J}) finite(x, "robot parameter");
  finite(s.robot.com_offset, "com_offset");
  for (const FrictionParams* f : {&s.plant_friction, &s.controller_friction})
    for (double x : {f->c_t, f->c_n, f->c_theta, f->mu_t, f->mu_n, f->g, f->v_reg}) {
      finite(x, "friction");
      if (x < 0.) e << "negative friction " << x << "; ";
    }
  if (!(s.plant.dt > 0.) || s.plant.dt > 0.1) e << "plant.dt = " << s.plant.dt << "; ";
  finite(s.duration, "duration");
  finite(s.control_period, "control_period");
  if (s.control_period < 0.) e << "control_period < 0; ";
  for (double x : {s.gains.serpenoid.alpha, s.gains.serpenoid.v, s.gains.serpenoid.T, s.gait.serpenoid.alpha,
                   s.gait.serpenoid.v, s.gait.serpenoid.T, s.gait.kp, s.gait.kd})
    finite(x, "serpenoid/gait");
  if (!s.gains.K_w1.allFinite() || !s.gains.K_w2.allFinite() || !s.gains.K_phi.allFinite())
    e << "non-finite gain; ";
  for (double x : {s.initial.x_h, s.initial.y_h, s.initial.theta_1}) finite(x, "initial pose");
  if (s.initial.phi.size() > 0 && !s.initial.phi.allFinite()) e << "non-finite initial.phi; ";
  const ReferenceSpec& r = s.reference;
  for (double x : {r.speed, r.turn_time, r.vx, r.radius, r.turn_rate}) finite(x, "reference");
  // origin, heading, L, b: NaN is the "default" sentinel; ±∞ is never meant.
  for (double x : {r.origin.x(), r.origin.y(), r.heading, r.L, r.b})
    if (std::isinf(x)) e << "infinite reference field; ";
  for (double x : {s.noise.torque_sigma, s.noise.measurement_sigma})
    if (!(x >= 0.) || !std::isfinite(x)) e << "noise sigma = " << x << "; ";
  const EkfOptions& k = s.ekf;
  for (double x :
       {k.sigma_tau, k.process_noise_pos, k.process_noise_angle, k.process_noise_vel, k.process_noise_rate})
    if (!(x >= 0.) || !std::isfinite(x)) e << "EKF noise = " << x << "; ";
  for (double x : {k.sigma_meas, k.initial_std_pos, k.initial_std_angle, k.initial_std_vel,
                   k.initial_std_rate, k.max_substep})
    if (!(x > 0.) || !std::isfinite(x)) e << "EKF option = " << x << " (must be > 0); ";
  for (const FailureSpec& f : s.failures)
    if (f.joint < 0 || f.joint >= s.robot.n - 1 || !(f.until > f.at) || !std::isfinite(f.at))
      e << "bad failure; ";
  return e.str();
}

struct Tally {
  long accepted = 0, rejected = 0, runs = 0, runs_diverged = 0, skipped_runs = 0;
  double slowest_s = 0.;
  std::string slowest_what;
};

// A short closed loop (≤ 0.05 s simulated, ≤ 400 control steps) of an accepted scenario.
void ShortRun(const Scenario& s, Tally& tally, const std::string& what) {
  const double t_end = std::min(s.duration, 0.05);
  const double plant_steps = std::max(t_end, s.control_dt()) / s.plant.dt;
  const double ekf_steps = s.estimator == EstimatorKind::kEkf
                               ? std::ceil(std::max(t_end, s.control_dt()) / s.ekf.max_substep)
                               : 0.;  // RK4 substeps of the EKF's predictions
  // Affordable runs only (the extremes test covers big n and small steps).
  if (s.robot.n > 40 || plant_steps > 4000. || ekf_steps > 4000.) {
    ++tally.skipped_runs;
    return;
  }
  try {
    Simulation sim(s);
    while (sim.time() < t_end - 0.5 * s.plant.dt && sim.steps() < 400)
      if (!sim.step()) break;
    ++tally.runs;
    if (sim.diverged()) {
      ++tally.runs_diverged;
      EXPECT_FALSE(sim.divergence_message().empty()) << what;
    } else {
      EXPECT_TRUE(sim.true_state().q.allFinite() && sim.true_state().qd.allFinite()) << what;
    }
  } catch (const InputError&) {
    ++tally.runs;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": the run threw " << e.what();
  }
}

TEST(FuzzScenario, MutatedDocumentsAreAcceptedValidOrRejectedNamingTheFile) {
  const std::vector<std::string> names = ListScenarios();
  ASSERT_GE(names.size(), 2u);
  const fs::path dir = fs::temp_directory_path() / ("snakesim_fuzz_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // SNAKESIM_FUZZ_SEED and SNAKESIM_FUZZ_COUNT explore further by hand; CI runs the fixed corpus.
  const char* seed_env = std::getenv("SNAKESIM_FUZZ_SEED");
  const char* count_env = std::getenv("SNAKESIM_FUZZ_COUNT");
  Rng rng(seed_env ? std::stoull(seed_env) : kSeed);
  const long mutants = count_env ? std::stol(count_env) : kMutants;
  std::unique_ptr<std::ofstream> log;  // SNAKESIM_FUZZ_LOG: every rejection message, to read them
  if (const char* p = std::getenv("SNAKESIM_FUZZ_LOG")) log = std::make_unique<std::ofstream>(p);
  Tally tally;
  long total = 0, failures_reported = 0;
  const auto t_start = std::chrono::steady_clock::now();

  const long per_file = (mutants + static_cast<long>(names.size()) - 1) / static_cast<long>(names.size());
  for (const std::string& name : names) {
    const std::string src = ResolveScenarioPath(name);
    const std::string text = Slurp(src);
    const json doc = LoadScenarioJson(src);
    for (long k = 0; k < per_file; ++k, ++total) {
      const std::string file = (dir / ("m" + std::to_string(total) + ".json")).string();
      const unsigned mode = static_cast<unsigned>(rng.below(3));  // 0: text, 1: document via file, 2: direct
      std::string mutated;
      json mdoc;
      if (mode == 0) {
        mutated = rng.percent(50) ? text : doc.dump(2);
        for (size_t m = 0, count = 1 + rng.below(3); m < count; ++m) MutateText(rng, mutated);
      } else {
        mdoc = doc;
        for (size_t m = 0, count = 1 + rng.below(3); m < count; ++m) MutateJson(rng, mdoc);
        if (mode == 1) mutated = mdoc.dump(rng.percent(50) ? 2 : -1);
      }
      const std::string what =
          "mutant " + std::to_string(total) + " of " + name + " (mode " + std::to_string(mode) + ")";
      const auto t0 = std::chrono::steady_clock::now();
      bool accepted = false;
      Scenario s;
      try {
        if (mode == 2) {
          s = ParseScenario(mdoc, file);
        } else {
          std::ofstream(file, std::ios::binary) << mutated;
          s = LoadScenario(file);
        }
        accepted = true;
      } catch (const InputError& e) {
        ++tally.rejected;
        const std::string msg = e.what();
        if (log) *log << what << ": " << msg.substr(0, 300) << "\n";
        if (msg.find(file) == std::string::npos || msg.size() > 4000) {
          if (failures_reported++ < 20)
            ADD_FAILURE() << what
                          << ": message does not name the file or is too long: " << msg.substr(0, 500);
        }
      } catch (const std::exception& e) {
        if (failures_reported++ < 20) ADD_FAILURE() << what << ": threw a non-InputError: " << e.what();
      }
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (dt > tally.slowest_s) tally.slowest_s = dt, tally.slowest_what = what;
      if (mode != 2) fs::remove(file);
      if (!accepted) continue;
      ++tally.accepted;
      const std::string bad = Invalid(s);
      if (!bad.empty() && failures_reported++ < 20)
        ADD_FAILURE() << what << ": accepted but invalid: " << bad;
      if (tally.accepted % 7 == 0) ShortRun(s, tally, what);
    }
  }
  fs::remove_all(dir);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  std::cout << "fuzz corpus: " << total << " mutants of " << names.size()
            << " shipped scenarios: " << tally.accepted << " accepted, " << tally.rejected << " rejected; "
            << tally.runs << " short runs (" << tally.runs_diverged << " diverged, " << tally.skipped_runs
            << " skipped as too costly); slowest document " << tally.slowest_s * 1e3 << " ms ("
            << tally.slowest_what << "); " << wall << " s in all\n";
  EXPECT_GE(total, std::min(mutants, 10000L));
  EXPECT_EQ(tally.accepted + tally.rejected, total);
  EXPECT_GT(tally.accepted, 100) << "the mutations should leave some documents valid";
  // A guard against a parser that hangs or goes quadratic, not a speed target: the slowest document takes
  // milliseconds on an idle machine, and a shared one (ctest -j, sanitizers, other builds) slows it 10-100x.
  EXPECT_LT(tally.slowest_s, 10.) << "a document took too long: " << tally.slowest_what;
}

// The inputs that broke the parser before (each was found by the corpus above), kept as plain cases.
std::string Rejection(const std::string& text, const std::string& file) {
  std::ofstream(file, std::ios::binary) << text;
  try {
    LoadScenario(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string DirectRejection(const json& j) {
  try {
    ParseScenario(j, "direct.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FuzzScenario, FormerCrashesAreClearErrors) {
  const std::string file =
      (fs::temp_directory_path() / ("snakesim_hostile_" + std::to_string(::getpid()) + ".json")).string();
  // A number beyond double: nlohmann throws out_of_range, not parse_error (was "internal error").
  std::string e = Rejection(R"({"duration": 1e999})", file);
  EXPECT_NE(e.find(file + ": not valid JSON"), std::string::npos) << e;
  EXPECT_NE(e.find("1e999"), std::string::npos) << e;
  // A million nested brackets: the value shown in the message was dump()ed recursively (stack overflow).
  const std::string deep = std::string(1000000, '[') + "1" + std::string(1000000, ']');
  e = Rejection(R"({"robot": {"n": )" + deep + "}}", file);
  EXPECT_NE(e.find("robot.n = [[["), std::string::npos) << e;
  EXPECT_LT(e.size(), 300u) << e;
  // A broken string after a long token: the JSON error quoted all of it.
  e = Rejection("{\"description\": \"" + std::string(1000000, 'a') + "\x01\"}", file);
  EXPECT_NE(e.find("line 1"), std::string::npos) << e;
  EXPECT_LT(e.size(), 400u) << e;
  // A huge unknown key is shown clipped, and matched against the known keys without O(|a| |b|) work.
  e = Rejection("{\"" + std::string(1000000, 'k') + "\": 1}", file);
  EXPECT_NE(e.find("unknown key 'kkk"), std::string::npos) << e;
  EXPECT_LT(e.size(), 400u) << e;
  fs::remove(file);
  // Values JSON text cannot hold, handed over directly (as a sweep edits a document).
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(DirectRejection({{"duration", nan}}).find("duration"), std::string::npos);
  EXPECT_NE(DirectRejection({{"plant", {{"dt", inf}}}}).find("plant.dt"), std::string::npos);
  EXPECT_NE(
      DirectRejection({{"reference", {{"type", "right_turn"}, {"origin", {nan, 0.}}}}}).find("origin[0]"),
      std::string::npos);
  // Invalid UTF-8 in a value shown in the message: dump() threw type_error 316.
  EXPECT_NE(DirectRejection({{"plant", {{"type", "\xff\xfe"}}}}).find("plant.type"), std::string::npos);
  EXPECT_NE(DirectRejection({{"robot", {{"n", std::numeric_limits<uint64_t>::max()}}}}).find("robot.n"),
            std::string::npos);
}

}  // namespace
}  // namespace snakesim
