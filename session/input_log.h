#pragma once
// The inputs of a run, recorded so that it can be rebuilt: a run is a pure function of its scenario (seed,
// plant, robot, reference, failures), what the Session carried over into it at its last reset or rebuild
// (live gains and control period, the reference the user chose, the failure schedule) and the requests
// applied since, each stamped with the number of control steps taken when it was applied:
//   x(k) = F(scenario, prologue, {(k_i, request_i) : k_i < k})
// Resimulating it (session/timeline.h) from t = 0 through the same code (ApplyRequests, Session::step)
// gives the same state to the last bit. ApplyRequests records what it applies; a reset or a rebuild starts
// a new log. Exports, steps and the timeline's own requests are not inputs.
#include <vector>

#include "session/requests.h"
#include "sim/scenario.h"

namespace snakesim {

struct LoggedInput {
  long step = 0;  // control steps taken when it was applied (it acts from step `step` on)
  Request request;
  double t = 0.;  // the run's time then [s] (the start of step `step`)
};

struct InputLog {
  Scenario scenario;                // the run's scenario since its last reset or rebuild
  std::vector<Request> prologue;    // what the Session carried over then, as requests applied at step 0
  std::vector<LoggedInput> inputs;  // in the order applied

  void restart(const Scenario& s, std::vector<Request> carried) {
    scenario = s;
    prologue = std::move(carried);
    inputs.clear();
  }
  void record(long step, double t, const Request& r) {
    if (IsRecordedInput(r)) inputs.push_back({step, r, t});
  }
  // Whether a request changes the run (and so is logged): not exports, saved scenarios, steps, resets or
  // the timeline's own.
  static bool IsRecordedInput(const Request& r);
};

}  // namespace snakesim
