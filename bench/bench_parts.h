#pragma once
// The measurements behind `snakesim bench`: per-step cost of each part of the loop at several n, real-time
// factors of whole scenarios, and the growth exponent of each cost with n. Each figure is the median over
// repeats of a timed batch of steps (steady_clock), so one noisy repeat does not move it.
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace snakesim::bench {

struct Figure {
  std::string key;    // JSON key, e.g. "step_us.controller.n10"
  double value = 0.;  // the median
  std::string unit;
  double target = 0.;  // 0: none
  bool higher_is_better = false;
};

struct BenchOptions {
  int repeats = 5;             // batches per figure; the median is reported
  double batch_seconds = 0.2;  // wall time of one batch (at least)
  std::vector<int> sizes = {5, 10, 20, 50, 100};
};

// Median of `repeats` batches of `step` calls; each batch lasts at least batch_seconds. Returns µs/call.
double MedianMicroseconds(const std::function<void()>& step, const BenchOptions& o);
// Least-squares slope of log(cost) against log(n).
double GrowthExponent(const std::vector<std::pair<int, double>>& n_cost);

}  // namespace snakesim::bench
