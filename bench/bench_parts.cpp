#include "bench/bench_parts.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

namespace snakesim::bench {

double ThreadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double MedianMicroseconds(const std::function<void()>& step, const BenchOptions& o) {
  // Calibrate the batch size on a short run.
  long calls = 1;
  for (;;) {
    const double t0 = ThreadSeconds();
    for (long i = 0; i < calls; ++i) step();
    const double s = ThreadSeconds() - t0;
    if (s > 0.02 || calls > (1L << 30)) {
      calls = std::max(1L, static_cast<long>(calls * o.batch_seconds / std::max(s, 1e-9)));
      break;
    }
    calls *= 4;
  }
  std::vector<double> per_call;
  for (int r = 0; r < o.repeats; ++r) {
    const double t0 = ThreadSeconds();
    for (long i = 0; i < calls; ++i) step();
    per_call.push_back(1e6 * (ThreadSeconds() - t0) / calls);
  }
  std::sort(per_call.begin(), per_call.end());
  return per_call[per_call.size() / 2];
}

double GrowthExponent(const std::vector<std::pair<int, double>>& n_cost) {
  double sx = 0., sy = 0., sxx = 0., sxy = 0.;
  const double k = static_cast<double>(n_cost.size());
  for (const auto& [n, c] : n_cost) {
    const double x = std::log(static_cast<double>(n)), y = std::log(c);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

double LoadAverage() {
  std::ifstream in("/proc/loadavg");
  double l = -1.;
  return in >> l ? l : -1.;
}

}  // namespace snakesim::bench
