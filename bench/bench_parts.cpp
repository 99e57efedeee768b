#include "bench/bench_parts.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace snakesim::bench {

double MedianMicroseconds(const std::function<void()>& step, const BenchOptions& o) {
  using clock = std::chrono::steady_clock;
  // Calibrate the batch size on a short run.
  long calls = 1;
  for (;;) {
    const auto t0 = clock::now();
    for (long i = 0; i < calls; ++i) step();
    const double s = std::chrono::duration<double>(clock::now() - t0).count();
    if (s > 0.02 || calls > (1L << 30)) {
      calls = std::max(1L, static_cast<long>(calls * o.batch_seconds / std::max(s, 1e-9)));
      break;
    }
    calls *= 4;
  }
  std::vector<double> per_call;
  for (int r = 0; r < o.repeats; ++r) {
    const auto t0 = clock::now();
    for (long i = 0; i < calls; ++i) step();
    per_call.push_back(std::chrono::duration<double, std::micro>(clock::now() - t0).count() / calls);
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

}  // namespace snakesim::bench
