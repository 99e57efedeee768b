#pragma once
// atlas_s for `snakesim bench` (issue 15): the wall time of
//   snakesim atlas case2_right_turn --joints all --times 0,25,50 --seeds 1,2,3 --jobs 2 --out TMPDIR
// (n = 10: joints 1-9 × 3 failure times × 3 seeds + the baseline per seed = 84 runs of 100 s with the EKF),
// run as a child process of the same executable, its output in TMPDIR/log.txt. Target ≤ 240 s. Not run
// under --quick or --no-atlas; missing (with the reason) when the executable has no `atlas` or it fails.
#include "bench/bench_parts.h"

namespace snakesim::bench {

Figure AtlasBenchFigure(const BenchOptions& o);

}  // namespace snakesim::bench
