#include "bench/frame_bench.h"

#include <imgui.h>

#include <algorithm>

#include "io/scenario_file.h"
#include "session/registry.h"
#include "session/soak.h"
#include "session/timeline.h"
#include "ui/headless/renderer.h"

namespace snakesim::bench {

std::vector<Figure> FrameFigures(const BenchOptions& o) {
  const int width = 1280, height = 800;
  const Scenario s = LoadScenario(ResolveScenarioPath("default"));
  Session session(s, RegisteredReferences());
  while (session.sim().time() < 10. && session.step()) {
  }
  ui::UiState state;
  state.scenario_names = ListScenarios();
  state.show_toolbar = state.show_controls = state.show_plots = true;
  state.show_help = false;  // a modal over the rest; `render --panels all` leaves it closed too
  const std::vector<std::string> sections = {"steering", "joints", "gains", "scenario", "view", "export"};
  state.open_sections = sections;
  state.fit_requested = true;

  ui::HeadlessRenderer r(width, height);
  if (!r.ok()) {
    const std::string why = "headless renderer unavailable: " + r.error();
    std::vector<Figure> out = {MakeFigure("frame_ms_headless", 0., "ms", 25.),
                               MakeFigure("frame_ms_ui", 0., "ms")};
    for (Figure& f : out) f.missing = why;
    return out;
  }
  RequestQueue q;
  ui::FrameInput in;
  in.dt = 1. / 60.;
  auto frame = [&](bool rasterize) {
    state.run.playing = false;  // a still frame: the same layout every time
    r.frame(state, session, q, in, rasterize);
    q.items.clear();
  };
  for (int k = 0; k < 3; ++k) {  // the first frames size the windows and open the sections
    frame(true);
    if (k == 0) {
      state.open_sections = sections;
      state.fit_requested = true;
    }
  }
  r.pixels();

  std::vector<double> full, ui_only;
  const int frames = std::max(1, o.frames);
  for (int rep = 0; rep < o.repeats; ++rep) {
    const double w0 = WallSeconds();
    for (int k = 0; k < frames; ++k) {
      frame(true);
      r.pixels();  // waits for llvmpipe to finish the frame
    }
    full.push_back(1e3 * (WallSeconds() - w0) / frames);
    const double c0 = ThreadSeconds();
    for (int k = 0; k < frames; ++k) frame(false);
    ui_only.push_back(1e3 * (ThreadSeconds() - c0) / frames);
  }
  auto timed = [&](std::vector<double>* full_ms, std::vector<double>* ui_ms) {
    for (int rep = 0; rep < o.repeats; ++rep) {
      const double w0 = WallSeconds();
      for (int k = 0; k < frames; ++k) {
        frame(true);
        r.pixels();
      }
      full_ms->push_back(1e3 * (WallSeconds() - w0) / frames);
      const double c0 = ThreadSeconds();
      for (int k = 0; k < frames; ++k) frame(false);
      ui_ms->push_back(1e3 * (ThreadSeconds() - c0) / frames);
    }
  };
  // What llvmpipe is given to rasterise (its cost is mostly per triangle): a count the machine's load does
  // not move, unlike the wall times.
  auto triangles = [&]() {
    frame(true);
    const ImDrawData* d = ImGui::GetDrawData();  // the renderer's context is current after a frame
    return d ? d->TotalIdxCount / 3 : 0;
  };
  std::vector<Figure> out = {MakeFigure("frame_ms_headless", Median(full), "ms", 25.),
                             MakeFigure("frame_ms_ui", Median(ui_only), "ms")};
  const int tri_short = triangles();
  // One simulated hour later (10 minutes with --quick), at full speed, then the same frames.
  const double fill_to = o.long_session_seconds;
  const double f0 = WallSeconds();
  while (session.sim().time() < fill_to && session.step()) {
  }
  const double fill_s = WallSeconds() - f0;
  for (int k = 0; k < 3; ++k) frame(true);
  r.pixels();
  std::vector<double> full_long, ui_long;
  timed(&full_long, &ui_long);
  const double base = out[0].value;
  out.push_back(MakeFigure("frame_ms_headless_long", Median(full_long), "ms", 1.15 * base));
  out.push_back(MakeFigure("frame_ms_ui_long", Median(ui_long), "ms"));
  out.push_back(
      MakeFigure("session_rss_mb_1h", 1e-3 * static_cast<double>(ReadMemory().rss_kb) * 1.024, "MB", 300.));
  out.push_back(MakeFigure("session_fill_s_1h", fill_s, "s"));
  out.push_back(MakeFigure("frame_triangles", tri_short, ""));
  out.push_back(MakeFigure("frame_triangles_long", triangles(), ""));
  // The record after the long session (session/record.h): its size on disk per simulated hour, and a
  // resume from 1 s before the end (the nearest keyframe, then the resimulation: session/resume.h).
  const double hours = session.sim().time() / 3600.;
  const double record_mb = session.record() ? 1e-6 * session.record()->bytes() : 0.;
  out.push_back(MakeFigure("record_mb_per_sim_hour", hours > 0. ? record_mb / hours : 0., "MB", 300.));
  const long row = RecordRowAtTime(session, session.sim().time() - 1.);
  const double r0 = WallSeconds();
  const std::string m = session.begin_resume(row, false);
  out.push_back(MakeFigure("resume_ms_after_1h", 1e3 * (WallSeconds() - r0), "ms", 500.));
  if (m.rfind("resumed", 0) != 0) out.back().missing = m;
  return out;
}

}  // namespace snakesim::bench
