#include "bench/frame_bench.h"

#include <imgui.h>

#include <algorithm>

#include "io/scenario_file.h"
#include "session/registry.h"
#include "session/soak.h"
#include "session/timeline.h"
#include "ui/headless/renderer.h"

namespace snakesim::bench {

namespace {

const std::vector<std::string> kSections = {"steering", "joints", "gains", "scenario", "view", "export"};

// The window's state with every panel and control section open (the help closed: a modal over the rest;
// `render --panels all` leaves it closed too), the view fitted.
ui::UiState AllPanelsOpen() {
  ui::UiState state;
  state.scenario_names = ListScenarios();
  state.show_toolbar = state.show_controls = state.show_plots = true;
  state.show_help = false;
  state.open_sections = kSections;
  state.fit_requested = true;
  return state;
}

// The frames the figures time: the same still frame of one session, again and again.
struct FrameLoop {
  ui::HeadlessRenderer& r;
  ui::UiState& state;
  Session& session;
  RequestQueue q;
  ui::FrameInput in;

  // One frame (rasterised or the UI's work alone), its requests dropped.
  void frame(bool rasterize) {
    state.run.playing = false;  // a still frame: the same layout every time
    r.frame(state, session, q, in, rasterize);
    q.items.clear();
  }
  // The first frames size the windows and open the sections.
  void warm_up() {
    for (int k = 0; k < 3; ++k) {
      frame(true);
      if (k == 0) {
        state.open_sections = kSections;
        state.fit_requested = true;
      }
    }
    r.pixels();
  }
  // Per repeat, the mean of `frames` full frames (wall ms, read back) and of as many UI-only ones (thread
  // CPU ms).
  void timed(int repeats, int frames, std::vector<double>* full_ms, std::vector<double>* ui_ms) {
    for (int rep = 0; rep < repeats; ++rep) {
      const double w0 = WallSeconds();
      for (int k = 0; k < frames; ++k) {
        frame(true);
        r.pixels();  // waits for llvmpipe to finish the frame
      }
      full_ms->push_back(1e3 * (WallSeconds() - w0) / frames);
      const double c0 = ThreadSeconds();
      for (int k = 0; k < frames; ++k) frame(false);
      ui_ms->push_back(1e3 * (ThreadSeconds() - c0) / frames);
    }
  }
  // What llvmpipe is given to rasterise (its cost is mostly per triangle): a count the machine's load does
  // not move, unlike the wall times.
  int triangles() {
    frame(true);
    const ImDrawData* d = ImGui::GetDrawData();  // the renderer's context is current after a frame
    return d ? d->TotalIdxCount / 3 : 0;
  }
};

// The figures after one simulated hour (10 minutes with --quick) at full speed, then the same frames: the
// frame times against base (frame_ms_headless), the memory, the fill time and both triangle counts.
void LongSessionFigures(FrameLoop& loop, const BenchOptions& o, int frames, double base, int tri_short,
                        std::vector<Figure>& out) {
  const double f0 = WallSeconds();
  while (loop.session.sim().time() < o.long_session_seconds && loop.session.step()) {
  }
  const double fill_s = WallSeconds() - f0;
  for (int k = 0; k < 3; ++k) loop.frame(true);
  loop.r.pixels();
  std::vector<double> full_long, ui_long;
  loop.timed(o.repeats, frames, &full_long, &ui_long);
  out.push_back(MakeFigure("frame_ms_headless_long", Median(full_long), "ms", 1.15 * base));
  out.push_back(MakeFigure("frame_ms_ui_long", Median(ui_long), "ms"));
  out.push_back(
      MakeFigure("session_rss_mb_1h", 1e-3 * static_cast<double>(ReadMemory().rss_kb) * 1.024, "MB", 300.));
  out.push_back(MakeFigure("session_fill_s_1h", fill_s, "s"));
  out.push_back(MakeFigure("frame_triangles", tri_short, ""));
  out.push_back(MakeFigure("frame_triangles_long", loop.triangles(), ""));
}

// The record after the long session (session/record.h): its size on disk per simulated hour, and a resume
// from 1 s before the end (the nearest keyframe, then the resimulation: session/resume.h).
void RecordFigures(Session& session, std::vector<Figure>& out) {
  const double hours = session.sim().time() / 3600.;
  const double record_mb = session.record() ? 1e-6 * session.record()->bytes() : 0.;
  out.push_back(MakeFigure("record_mb_per_sim_hour", hours > 0. ? record_mb / hours : 0., "MB", 300.));
  const long row = RecordRowAtTime(session, session.sim().time() - 1.);
  const double r0 = WallSeconds();
  const std::string m = session.begin_resume(row, false);
  out.push_back(MakeFigure("resume_ms_after_1h", 1e3 * (WallSeconds() - r0), "ms", 500.));
  if (m.rfind("resumed", 0) != 0) out.back().missing = m;
}

}  // namespace

std::vector<Figure> FrameFigures(const BenchOptions& o) {
  const int width = 1280, height = 800;
  const Scenario s = LoadScenario(ResolveScenarioPath("default"));
  Session session(s, RegisteredReferences());
  while (session.sim().time() < 10. && session.step()) {
  }
  ui::UiState state = AllPanelsOpen();
  ui::HeadlessRenderer r(width, height);
  if (!r.ok()) {
    const std::string why = "headless renderer unavailable: " + r.error();
    std::vector<Figure> out = {MakeFigure("frame_ms_headless", 0., "ms", 25.),
                               MakeFigure("frame_ms_ui", 0., "ms")};
    for (Figure& f : out) f.missing = why;
    return out;
  }
  FrameLoop loop{r, state, session, {}, {}};
  loop.in.dt = 1. / 60.;
  loop.warm_up();
  std::vector<double> full, ui_only;
  const int frames = std::max(1, o.frames);
  loop.timed(o.repeats, frames, &full, &ui_only);
  std::vector<Figure> out = {MakeFigure("frame_ms_headless", Median(full), "ms", 25.),
                             MakeFigure("frame_ms_ui", Median(ui_only), "ms")};
  const int tri_short = loop.triangles();
  LongSessionFigures(loop, o, frames, out[0].value, tri_short, out);
  RecordFigures(session, out);
  return out;
}

}  // namespace snakesim::bench
