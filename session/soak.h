#pragma once
// A live session without a person (`snakesim soak`): every few simulated seconds a random request is posted
// to a Session — a joint fails or is repaired, a failure is scheduled, the gains change (the scenario's, each
// scaled by a factor in [1/2, 2]), the operator's command or steering target changes, or another scripted
// reference takes over — and the loop (session/loop.h) applies it between steps and advances the run, as it
// does for the window. So an hour of soak runs exactly the code a person's hour in the app runs: requests,
// history, trace spool, metrics.
//
// Memory: the history the plots draw grows until it holds History::capacity samples, then stays bounded;
// the resident set is read (VmHWM, VmRSS of /proc/self/status) at the start, after the first simulated
// minute, when the history is first full, and at the end. The trace spool is a temporary file (on disk).
#include <functional>
#include <string>

#include "sim/scenario.h"

namespace snakesim {

struct SoakOptions {
  double sim_hours = 1.;
  unsigned seed = 1;
  double event_period = 5.;    // mean simulated time between events [s]
  double frame_seconds = 0.1;  // simulated time per loop frame [s]
};

struct Memory {
  long hwm_kb = -1, rss_kb = -1;  // peak and current resident set; −1 not read
  bool read() const { return hwm_kb >= 0; }
};
Memory ReadMemory();  // this process's, from /proc/self/status

struct SoakReport {
  double sim_seconds = 0., wall_seconds = 0.;
  long steps = 0, plant_steps = 0, frames = 0;
  long failures = 0, repairs = 0, scheduled = 0, gain_changes = 0, operator_changes = 0, target_changes = 0,
       scripted_changes = 0;
  long non_finite = 0;
  bool diverged = false;
  std::string divergence;
  double max_err_pos = 0., mean_err_pos = 0.;  // head position error [m]
  long spool_rows = 0;
  Memory at_start, after_minute, history_full, at_end;
  double history_full_at = -1.;  // simulated time the history first held its capacity [s]; −1 never
};

// Runs the soak on scenario s (cost-descent controller; its failures are left to the soak). progress is
// called about every 600 simulated seconds.
SoakReport RunSoak(const Scenario& s, const SoakOptions& o,
                   const std::function<void(const SoakReport&)>& progress = {});

}  // namespace snakesim
