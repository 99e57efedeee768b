#pragma once
// The recovery criterion of the atlas, `snakesim tune` and the reports (issue 24):
//   a run with a failure at t recovers  ⇔  it did not diverge and
//       r = ē_after / ē_healthy(t) ≤ within   (default within = 1.5),
//   ē_after = mean_err_pos_after_failure (sim/metrics.h: the time mean of e_p from the first failed control
//   step to the end), ē_healthy(t) = the same seed's healthy run's mean e_p over the same window [t, t_f]
//   (RunOptions::err_pos_windows). r is the run's recovery ratio (∞ when it diverged or either mean is not
//   finite).
//   A cell (its joints, time and mode, for one controller) recovers ⇔ at least 70 % of its seeds' runs
//   recover.
#include <cmath>
#include <limits>

#include "sim/metrics.h"

namespace snakesim {

constexpr double kDefaultRecoveredWithin = 1.5;
constexpr double kCellRecoveredFraction = 0.7;

inline double RecoveryRatio(const Metrics& failed, double healthy_window_err_pos) {
  const double after = failed.get("mean_err_pos_after_failure");
  if (failed.diverged || !std::isfinite(after) || !std::isfinite(healthy_window_err_pos) ||
      !(healthy_window_err_pos > 0.))
    return std::numeric_limits<double>::infinity();
  return after / healthy_window_err_pos;
}

inline bool RunRecovers(double ratio, double within) { return ratio <= within; }

// recovered of `seeds` runs: at least 70 % (compared in integers: 10 · recovered ≥ 7 · seeds).
inline bool CellRecovers(int recovered, int seeds) { return seeds > 0 && 10 * recovered >= 7 * seeds; }

}  // namespace snakesim
