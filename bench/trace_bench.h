#pragma once
// Figures of the trace writers for `snakesim bench` (io/trace_writer.h):
//   trace_mb_100s.csv, trace_mb_100s.h5: the size of the trace of a 100 s case1_right_turn_truth run (every
//     1 ms control step, n = 10) as trace.csv and as trace.h5 [MB = 1e6 bytes]; with --quick the run is
//     shorter and the size is scaled to 100 s;
//   run_wall_ratio_trace: wall time of that run writing its trace.h5 over the same run with --trace none
//     (medians of alternating repeats); target <= 1.3 (issue 16); run_cpu_ratio_trace: the same in the
//     thread's CPU time.
#include <vector>

#include "bench/bench_parts.h"

namespace snakesim::bench {

std::vector<Figure> TraceFigures(const BenchOptions& o);

}  // namespace snakesim::bench
