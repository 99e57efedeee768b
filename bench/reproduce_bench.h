#pragma once
// reproduce_s for `snakesim bench`: the wall time of `snakesim reproduce --out TMPDIR --jobs 2` on both
// cores, run as a child process of the same executable (/proc/self/exe), its output kept in TMPDIR/log.txt.
// Target ≤ 180 s (issue 7). Missing (with the reason) when the executable has no `reproduce` command or
// the run fails.
#include "bench/bench_parts.h"

namespace snakesim::bench {

Figure ReproduceFigure(const BenchOptions& o);

}  // namespace snakesim::bench
