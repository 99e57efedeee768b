#pragma once
// Frame figures for `snakesim bench`: the UI at 1280×800 with every panel and control section open, on the
// default scenario 10 simulated seconds in (so that the plots have history), through the same frame
// function as the window (ui/frame.h) in the headless renderer that `snakesim render` uses.
//   frame_ms_headless: one frame built (ImGui layout and draw lists), rasterised by OSMesa (llvmpipe) and
//                      read back, as `snakesim render` does for its image; wall time, since llvmpipe
//                      rasterises on its own threads. Target ≤ 25 ms (issue 7).
//   frame_ms_ui:       the same frame's UI work alone (input, layout, draw lists, requests; rasterize =
//                      false), what an interactive frame costs before GL presents it; thread CPU time.
//   frame_ms_headless_long, frame_ms_ui_long: the same two frames after the Session has been filled to one
//                      simulated hour at full speed (session.step() in a loop, no frames between): the frame
//                      cost must not grow with the session's length (target of the first: ≤ 1.15 ×
//                      frame_ms_headless, issue 13).
//   session_rss_mb_1h: the resident set (VmRSS) of the process then, holding that Session with the plots
//                      drawn [MB = 10⁶ bytes] (target ≤ 300). The full-rate trace spool is a file on disk.
//   session_fill_s_1h: the wall time the hour took to fill (no target: what the bench pays for the above).
//                      --quick fills 10 simulated minutes instead and keeps the keys' names.
//   frame_triangles, frame_triangles_long: the triangles of the two frames (ImDrawData index count / 3),
//                      what llvmpipe rasterises; unlike the wall times, the machine's load does not move
//                      them.
#include <vector>

#include "bench/bench_parts.h"

namespace snakesim::bench {

std::vector<Figure> FrameFigures(const BenchOptions& o);

}  // namespace snakesim::bench
