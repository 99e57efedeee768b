#pragma once
// tune_s for `snakesim bench --tune` (issue 24): the wall time of a 200-evaluation BOBYQA tuning of three
// gains over a 27-run failure set,
//   snakesim tune case3_right_turn --param controller.gains.K_w2.0 --range 50:2000 --log
//     --param controller.gains.K_w1.0 --range 0.5:8 --log --param controller.gains.K_phi --tie --range 1:100
//     --log --joints all --times 0,25,50 --tune-seeds 1 --objective recovery_ratio --budget 200 --jobs 2
// (9 joints × 3 times + the healthy baseline = 28 runs of 100 s with the EKF per evaluation), run as a child
// process of the same executable, its output in TMPDIR/log.txt. Target ≤ 1800 s. With --tune-budget N < 200
// only N evaluations run: tune_eval_s (the wall time per evaluation) is measured and tune_s is missing, its
// reason giving 200 × tune_eval_s as a projection, not a measurement.
#include <vector>

#include "bench/bench_parts.h"

namespace snakesim::bench {

std::vector<Figure> TuneBenchFigures(int budget);

}  // namespace snakesim::bench
