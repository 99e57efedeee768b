#pragma once
// py_step_us for `snakesim bench`: µs of one snakesim.Simulation.step() called from Python at n = 10, on the
// scenario of step_us.loop_truth.n10 (loop_bench.h), measured by `python3 -m snakesim._bench`
// (python/snakesim/_bench.py: thread CPU time, median of batches, as bench_parts.h) in a child process that
// inherits the bench's CPU pinning. Target (issue 16): ≤ 1.5 × step_us.loop_truth.n10 + 2 µs, i.e. the
// module (the Session around the Simulation, the call from Python) adds at most half a step and 2 µs.
// Missing, with the reason, when the module was not built (SNAKESIM_PYTHON=OFF), its interpreter is not
// there, or the child cannot import snakesim or fails.
#include "bench/bench_parts.h"

namespace snakesim::bench {

// loop_truth_n10_us: the measured step_us.loop_truth.n10 (≤ 0: unknown, the figure gets no target).
Figure PythonStepFigure(const BenchOptions& o, double loop_truth_n10_us);

}  // namespace snakesim::bench
