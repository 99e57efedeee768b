#pragma once
// Run metrics, accumulated row by row over a run.
//   head_travel: path length of the head; forward_progress: head displacement along the initial heading.
//   max_tau_norm = max_t ‖τ(t)‖, max_abs_phi = max_{t,i} |φ_i(t)|.
#include <string>
#include <utility>
#include <vector>

#include "sim/simulation.h"

namespace snakesim {

struct Metrics {
  std::vector<std::pair<std::string, double>> values;  // in output order
  bool diverged = false;
  std::string divergence;  // message when diverged

  double get(const std::string& key) const;  // NaN if absent
  void set(const std::string& key, double v);
};

class MetricsAccumulator {
 public:
  void add(const TraceRow& row);
  Metrics finish(const Simulation& sim) const;

 private:
  long rows_ = 0;
  bool have_start_ = false;
  double x0_ = 0., y0_ = 0., heading0_ = 0.;
  double last_x_ = 0., last_y_ = 0.;
  double travel_ = 0.;
  double max_tau_norm_ = 0., max_abs_phi_ = 0.;
};

}  // namespace snakesim
