#pragma once
// The measurements behind `snakesim bench`: per-step cost of each part of the loop at several n, real-time
// factors of whole scenarios, and the growth exponent of each cost with n. Each figure is the median over
// repeats of a timed batch of steps, so one noisy repeat does not move it.
//
// Clock: the CPU time of the calling thread (CLOCK_THREAD_CPUTIME_ID), not the wall clock. The targets are
// for one core of a 2-core machine that other jobs share; a thread's CPU time is what one core spends on
// it, whatever else is runnable, while wall time would charge it for the time it waited. Figures that use
// other threads or processes (llvmpipe's rasteriser, `snakesim reproduce --jobs 2`) are wall time, and
// the bench prints the load average beside them.
#include <algorithm>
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
  std::string missing;  // non-empty: could not be measured, and why (value meaningless; JSON null)
};

// A measured figure (no missing reason).
inline Figure MakeFigure(std::string key, double value, std::string unit, double target = 0.,
                         bool higher_is_better = false) {
  Figure f;
  f.key = std::move(key);
  f.value = value;
  f.unit = std::move(unit);
  f.target = target;
  f.higher_is_better = higher_is_better;
  return f;
}

struct BenchOptions {
  int repeats = 5;             // batches per figure; the median is reported
  double batch_seconds = 0.2;  // CPU time of one batch (at least)
  std::vector<int> sizes = {5, 10, 20, 50, 100};
  double rtf_seconds = 20.;     // simulated time of each real-time-factor run
  double trace_seconds = 100.;  // simulated time of the trace-size and trace-overhead runs
  int frames = 30;              // timed frames per repeat of the frame figures
  double long_session_seconds = 3600.;  // simulated time of the Session of the *_long frame figures [s]
  bool reproduce = true;        // time `snakesim reproduce` (minutes)
  bool atlas = true;            // time `snakesim atlas` of case2_right_turn (atlas_s, minutes)
};

// CPU seconds used by the calling thread so far.
double ThreadSeconds();
// Wall seconds on a monotonic clock.
double WallSeconds();
// The median of v (the upper one of an even count).
inline double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median of `repeats` batches of `step` calls; each batch lasts at least batch_seconds of thread CPU
// time. Returns µs/call.
double MedianMicroseconds(const std::function<void()>& step, const BenchOptions& o);
// Least-squares slope of log(cost) against log(n).
double GrowthExponent(const std::vector<std::pair<int, double>>& n_cost);
// The 1-minute load average (/proc/loadavg), or −1.
double LoadAverage();

}  // namespace snakesim::bench
