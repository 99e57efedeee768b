// `snakesim replay DIR|trace.csv|trace.h5 [--scenario NAME] [--video OUT.mp4 [--fps F] [--size WxH]]`: a
// recorded trace in the window with the live session's timeline, plots and viewport (the robot drawn from
// the trace's state columns; nothing is simulated), or as a video (headless).
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/gui.h"
#include "app/replay_source.h"
#include "app/video.h"
#include "app/window_glfw.h"
#include "io/assets.h"
#include "io/json_reader.h"
#include "session/registry.h"
#include "session/timeline.h"
#include "ui/headless/renderer.h"

namespace snakesim::app {

namespace {
struct ReplayArgs {
  std::string trace, scenario, video, size = "1280x800", dump_state;
  double fps = 30., quit_after = 0.;
  bool paused = false;
};

int ReplayVideo(const ReplayArgs& a, const ReplaySource& src) {
  int w = 0, h = 0;
  if (std::sscanf(a.size.c_str(), "%dx%d", &w, &h) != 2 || w < 64 || h < 64 || w > 8192 || h > 8192)
    throw InputError("--size " + a.size + ": expected WxH, e.g. 1280x800 (64 … 8192)");
  if (FindFfmpeg().empty())
    throw InputError(
        "--video " + a.video +
        ": the ffmpeg program is not on PATH (install the Debian package 'ffmpeg'; scripts/setup.sh "
        "does)");
  Session session(src.scenario, RegisteredReferences());
  LoadReplay(src, session);
  if (session.rows() == 0) throw InputError(src.trace + ": no rows to replay");
  ui::HeadlessRenderer r(w, h);
  if (!r.ok()) throw InputError("replay --video: headless renderer unavailable: " + r.error());
  ui::UiState ui;
  ui.scenario_names = ListScenarios();
  ui.timeline.replay = true;
  ui.timeline.row = 0;
  ui.rendered = true;
  ui.fit_requested = true;
  VideoWriter video({a.video, w, h, a.fps});
  RequestQueue q;
  const double end = RecordEndTime(session);
  const long frames = std::lround(end * a.fps);
  for (long k = -2; k < frames; ++k) {
    ui.timeline.row = RecordRowAtTime(session, static_cast<double>(std::max(0L, k)) / a.fps);
    SyncTimeline(ui.timeline, session);
    ui.run.playing = true;
    if (k == -1) ui.fit_requested = true;
    r.frame(ui, session, q, ui::FrameInput{1. / a.fps, {}});
    q.items.clear();
    if (k >= 0) video.frame(r.pixels());
  }
  video.close();
  std::cout << fmt::format("wrote {} ({}x{}, {} frames at {:g} fps, {} rows of {}, t = 0 … {:.3f} s)\n",
                           a.video, w, h, video.frames(), a.fps, session.rows(), src.trace, end);
  return 0;
}
}  // namespace

Action AddReplayCommand(CLI::App& app) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* c =
      app.add_subcommand("replay", "Open a recorded trace (DIR, trace.csv or trace.h5) with the timeline");
  c->add_option("trace", a->trace, "A directory with trace.h5 or trace.csv, or the trace file")->required();
  c->add_option("--scenario", a->scenario,
                "The scenario that drew it (default: from metrics.json beside it)");
  c->add_option("--video", a->video, "Write the replay as a video instead (headless; needs ffmpeg)");
  c->add_option("--fps", a->fps, "--video: frames per second of trace time")
      ->check(CLI::Range(1., 240.))
      ->capture_default_str();
  c->add_option("--size", a->size, "--video: frame size WxH")->capture_default_str();
  c->add_option("--dump-state", a->dump_state, "As gui --dump-state");
  c->add_option("--quit-after", a->quit_after, "Quit after this many wall-clock seconds")
      ->check(CLI::Range(0., 1e7));
  c->add_flag("--paused", a->paused, "Start paused (at t = 0)");
  return [c, a]() -> int {
    if (!c->parsed()) return -1;
    const ReplaySource src = ResolveReplay(a->trace, a->scenario);
    if (!a->video.empty()) return ReplayVideo(*a, src);
    GuiOptions g;
    g.scenario = src.scenario.source.empty() ? src.scenario.name : src.scenario.source;
    g.replay = src.trace;
    g.replay_scenario = std::make_shared<Scenario>(src.scenario);
    g.dump_state = a->dump_state;
    g.quit_after = a->quit_after;
    g.paused = a->paused;
    std::string why;
    const int rc = RunWindow(g, &why);
    if (rc != kNoDisplay) return rc;
    std::cout << "snakesim: no display (" << why << "); replay " << src.trace
              << " --video OUT.mp4 renders it headless\n";
    return 1;
  };
}

}  // namespace snakesim::app
