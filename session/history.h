#pragma once
// What the live plots and the head trail draw: the session's trace rows, decimated to a fixed sample period
// and kept as one array per channel (so a plot series is a pointer and a count).
//   e_p = ‖p^r − p_h‖,  e_θ = wrap(θ^r − θ_h) ∈ (−π, π]   (the paper's position and heading errors)
#include <cstddef>
#include <vector>

#include "sim/simulation.h"

namespace snakesim {

struct History {
  double sample_period = 0.01;    // [s] between stored samples (every control step when it is longer)
  std::size_t capacity = 200000;  // samples kept; the oldest half is dropped beyond it

  std::vector<double> t, x_h, y_h, theta_h, xr, yr, thetar, e_pos, e_theta, V, tau_norm;
  // θ_h^r wrapped to (−π, π] (sim/angles.h), and θ_h on its branch, θ_h^r wrapped − e_θ (so the gap drawn
  // between them is the heading error, never 2π, and θ_h may lie just outside (−π, π]); NaN at the sample
  // where one jumps by more than π, so that a plot breaks its line there instead of drawing the jump (the
  // plots' default).
  std::vector<double> theta_hw, thetarw;
  std::vector<std::vector<double>> tau;  // [joint][sample], applied torque

  void clear(int joints);
  // Stores the row if at least sample_period has passed since the last stored one.
  void add(const TraceRow& row);
  std::size_t size() const { return t.size(); }
  bool empty() const { return t.empty(); }
  // Drops the samples at t ≥ t0 (a resume to t0: the run goes on from there).
  void truncate_from(double t0);
  // Index of the first sample with t ≥ t0 (size() if none).
  std::size_t first_at_or_after(double t0) const;
  // Samples dropped from the front since clear(), and clear()s so far: sample i of the arrays is sample
  // dropped + i of this generation (session/history_path.h follows the history incrementally with these).
  std::size_t dropped = 0;
  unsigned generation = 0;

 private:
  void drop_oldest(std::size_t count);
  double next_t_ = 0.;
};

}  // namespace snakesim
