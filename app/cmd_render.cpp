// `snakesim render SCENARIO [--at T] [--size WxH] [--panels LIST] [--open LIST] [--tab TAB] --out PNG`
// `snakesim render SCENARIO --video OUT.mp4 [--from T0] [--to T1] [--fps 30] [--size WxH] …`: the same UI
// frames from T0 to T1 (default: the scenario's duration), one per 1/fps of sim time, piped to ffmpeg
// (app/video.h): (T1 − T0) · fps frames.
// `snakesim render --trace TRACE --at T --out PNG`: the instant T of a recorded trace (DIR, trace.csv or
// trace.h5; app/replay_source.h), drawn as `snakesim replay` shows it.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/gui.h"
#include "app/progress.h"
#include "app/replay_source.h"
#include "app/video.h"
#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "io/scenario_file.h"
#include "session/registry.h"
#include "session/requests.h"
#include "session/timeline.h"
#include "ui/headless/render.h"
#include "ui/headless/renderer.h"

namespace snakesim::app {

namespace {
struct RenderArgs {
  std::string scenario = "default", out, size = "1280x800", panels = "all", tab, video, trace;
  bool scenario_given = false;
  std::vector<std::string> open;
  std::vector<int> fail;
  double at = 0., scale = 1., from = 0., to = -1., fps = 30.;
};

// The frames of --video: the session stepped to T0 + k / fps, the UI drawn as `render` draws it, piped to
// ffmpeg. Returns the frame count.
long RenderVideo(const RenderArgs& a, const ui::RenderOptions& o, Session& session, double t1) {
  ui::HeadlessRenderer r(o.width, o.height, o.scale);
  if (!r.ok()) throw InputError("render --video: headless renderer unavailable: " + r.error());
  ui::UiState ui;
  ui.scenario_names = ListScenarios();
  ui.show_toolbar = o.toolbar;
  ui.show_controls = o.controls;
  ui.show_plots = o.plots;
  ui.show_help = o.help;
  ui.open_sections = o.open;
  ui.select_plot_tab = o.plot_tab;
  ui.fit_requested = true;
  VideoWriter video({a.video, o.width, o.height, a.fps});
  RequestQueue q;
  const long frames = std::lround((t1 - a.from) * a.fps);
  Progress progress("render --video " + session.scenario().name, 1.);
  for (long k = -2; k < frames; ++k) {  // two frames first: the panels find their sizes
    const double t = a.from + static_cast<double>(std::max(0L, k)) / a.fps;
    while (session.sim().time() < t - 1e-9 && session.step()) {
    }
    ui.run.playing = !session.sim().diverged();
    ui.rendered = true;
    ui.run.rtf = ui.run.playing ? 1. : 0.;
    ui.run.lagging = 0.;
    if (k == -1) {
      ui.fit_requested = true;
      ui.open_sections = o.open;
    }
    r.frame(ui, session, q, ui::FrameInput{1. / a.fps, {}});
    q.items.clear();
    if (k >= 0) video.frame(r.pixels());
    if (progress.enabled() && k % 16 == 0) progress.time(t, t1);
  }
  video.close();
  return video.frames();
}

// The picture's options from the command line (size, scale, panels, sections, plot tab).
ui::RenderOptions RenderOptionsOf(const RenderArgs& a) {
  ui::RenderOptions o;
  o.at = a.at;
  o.scale = static_cast<float>(a.scale);
  if (std::sscanf(a.size.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 64 || o.height < 64 ||
      o.width > 8192 || o.height > 8192)
    throw InputError("--size " + a.size + ": expected WxH, e.g. 1280x800 (64 … 8192)");
  if (const std::string e = ui::ParsePanels(a.panels, &o); !e.empty()) throw InputError("--panels: " + e);
  o.open = a.open;
  o.plot_tab = a.tab;
  return o;
}

// The UI of session as ui shows it, rendered headless and saved as the PNG out; an empty image after a
// render error (said on stderr).
ui::Image RenderPng(Session& session, ui::UiState& ui, const ui::RenderOptions& o, const std::string& out) {
  std::string err;
  ui::Image im = ui::RenderSession(session, ui, o, &err);
  if (im.empty()) {
    std::cerr << "snakesim: render: " << err << "\n";
    return im;
  }
  if (const std::string e = ui::SavePng(out, im); !e.empty()) throw InputError(e);
  return im;
}

// render --trace: the UI at a time of a recorded trace, as a PNG.
int RenderTrace(const RenderArgs& a, ui::RenderOptions o) {
  if (!a.video.empty() || !a.fail.empty())
    throw InputError("render --trace: --video and --fail do not apply to a trace (snakesim replay --video)");
  if (a.out.empty()) throw InputError("render --trace: --out PNG is required");
  PrepareOutputDir(std::filesystem::path(a.out).parent_path().empty()
                       ? std::string(".")
                       : std::filesystem::path(a.out).parent_path().string(),
                   "--out");
  const ReplaySource src = ResolveReplay(a.trace, a.scenario_given ? a.scenario : "");
  Session session(src.scenario, RegisteredReferences());
  LoadReplay(src, session);
  if (session.rows() == 0) throw InputError(src.trace + ": no rows");
  ui::UiState ui;
  ui.scenario_names = ListScenarios();
  ui.timeline.replay = true;
  ui.timeline.row = RecordRowAtTime(session, a.at);
  o.at = 0.;
  const ui::Image im = RenderPng(session, ui, o, a.out);
  if (im.empty()) return 1;
  std::cout << fmt::format("wrote {} ({}x{}, {} at t = {:.3f} s of {})\n", a.out, im.width, im.height,
                           src.scenario.name, ShownTime(ui.timeline, session), src.trace);
  return 0;
}

int DoRender(const RenderArgs& a) {
  ui::RenderOptions o = RenderOptionsOf(a);
  if (!a.trace.empty()) return RenderTrace(a, o);
  const Scenario s = LoadScenario(ResolveScenarioPath(a.scenario));
  for (int j : a.fail) {
    if (j < 1 || j > s.robot.n - 1)
      throw InputError(fmt::format("--fail {}: joints are 1 … {}", j, s.robot.n - 1));
    o.fail.push_back(j - 1);
  }
  // The PNG's directory before the simulation (which `--at` can make long).
  const bool video = !a.video.empty();
  if (video == !a.out.empty())
    throw InputError(video ? "render: --out PNG or --video MP4, not both"
                           : "render: --out PNG (or --video MP4) is required");
  const std::string out = video ? a.video : a.out;
  const std::string dir = std::filesystem::path(out).parent_path().string();
  if (std::filesystem::path(out).filename().empty()) throw InputError("--out '" + out + "': empty file name");
  PrepareOutputDir(dir.empty() ? "." : dir, video ? "--video" : "--out");
  const double t1 = a.to >= 0. ? a.to : s.duration;
  if (video) {
    if (FindFfmpeg().empty())
      throw InputError(
          "--video " + a.video +
          ": the ffmpeg program is not on PATH (install the Debian package 'ffmpeg'; scripts/setup.sh "
          "does)");
    if (!(t1 > a.from)) throw InputError(fmt::format("--to {}: must be after --from {}", t1, a.from));
    o.at = a.from;
  }
  Session session(s, RegisteredReferences());
  {
    // The failures first, then whole control steps up to --at (what ui::RenderSession does, which then has
    // nothing left to step), with progress on a terminal.
    RequestQueue q;
    for (int j : o.fail) q.post(SetJointFailed{j, true});
    ApplyRequests(session, q);
    o.fail.clear();
    Progress progress("render " + s.name, 1.);
    while (session.sim().time() < o.at - 1e-9 && session.step())
      if (progress.enabled() && session.sim().steps() % 256 == 0) progress.time(session.sim().time(), o.at);
  }
  if (video) {
    const long frames = RenderVideo(a, o, session, t1);
    std::cout << fmt::format("wrote {} ({}x{}, {} frames at {:g} fps, {} from t = {:.3f} to {:.3f} s{})\n",
                             a.video, o.width, o.height, frames, a.fps, s.name, a.from, session.sim().time(),
                             session.sim().diverged() ? ", diverged" : "");
    return 0;
  }
  ui::UiState ui;
  ui.scenario_names = ListScenarios();
  const ui::Image im = RenderPng(session, ui, o, a.out);
  if (im.empty()) return 1;
  std::cout << fmt::format("wrote {} ({}x{}, {} at t = {:.3f} s{})\n", a.out, im.width, im.height, s.name,
                           session.sim().time(), session.sim().diverged() ? ", diverged" : "");
  return 0;
}
}  // namespace

Action AddRenderCommand(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* c =
      app.add_subcommand("render", "Run a scenario to a time headless and write the UI as a PNG (OSMesa)");
  c->add_option("scenario", a->scenario, "Scenario file or registered name")->capture_default_str();
  c->add_option("--trace", a->trace,
                "Draw the instant --at of this recorded trace (DIR, trace.csv or trace.h5)");
  c->add_option("--at", a->at, "Simulate to this time first [s]")
      ->check(CLI::Range(0., 1e6))
      ->capture_default_str();
  c->add_option("--size", a->size, "Image size WxH")->capture_default_str();
  c->add_option("--scale", a->scale, "UI scale (HiDPI)")->check(CLI::Range(0.5, 4.))->capture_default_str();
  c->add_option("--panels", a->panels, "Panels shown: toolbar,controls,plots,help, all or none")
      ->capture_default_str();
  c->add_option("--open", a->open, "Control sections open: steering joints gains scenario view export")
      ->delimiter(',')
      ->check(CLI::IsMember({"steering", "joints", "gains", "scenario", "view", "export"}));
  c->add_option("--tab", a->tab, "Plots tab")->check(CLI::IsMember({"tracking", "errors", "cost"}));
  c->add_option("--fail", a->fail, "Joints (1-based) failed from t = 0")->delimiter(',');
  c->add_option("--out", a->out, "PNG file to write");
  c->add_option("--video", a->video, "Write a video of the UI from --from to --to instead (ffmpeg)");
  c->add_option("--from", a->from, "--video: first frame's time [s]")
      ->check(CLI::Range(0., 1e6))
      ->capture_default_str();
  c->add_option("--to", a->to, "--video: end time [s] (default: the scenario's duration)")
      ->check(CLI::Range(0., 1e6));
  c->add_option("--fps", a->fps, "--video: frames per second of sim time")
      ->check(CLI::Range(1., 240.))
      ->capture_default_str();
  return [c, a]() -> int {
    if (!c->parsed()) return -1;
    a->scenario_given = c->count("scenario") > 0;
    return DoRender(*a);
  };
}

}  // namespace snakesim::app
