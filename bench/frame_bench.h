#pragma once
// Frame figures for `snakesim bench`: the UI at 1280×800 with every panel and control section open, on the
// default scenario 10 simulated seconds in (so that the plots have history), through the same frame
// function as the window (ui/frame.h) in the headless renderer that `snakesim render` uses.
//   frame_ms_headless: one frame built (ImGui layout and draw lists), rasterised by OSMesa (llvmpipe) and
//                      read back, as `snakesim render` does for its image; wall time, since llvmpipe
//                      rasterises on its own threads. Target ≤ 25 ms (issue 7).
//   frame_ms_ui:       the same frame's UI work alone (input, layout, draw lists, requests; rasterize =
//                      false), what an interactive frame costs before GL presents it; thread CPU time.
#include <vector>

#include "bench/bench_parts.h"

namespace snakesim::bench {

std::vector<Figure> FrameFigures(const BenchOptions& o);

}  // namespace snakesim::bench
