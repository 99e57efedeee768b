// `snakesim script FILE [--headless] [--scenario NAME] [--out DIR] [--size WxH]`: replay a scripted
// session (ui/script.h) in the window, or headless (OSMesa) with --headless or without a display.
// `--video OUT.mp4`: headless, every second frame (30 fps of script time) piped to ffmpeg (app/video.h).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "app/gui.h"
#include "app/video.h"
#include "app/window_glfw.h"
#include "io/json_reader.h"
#include "io/scenario_file.h"
#include "session/registry.h"
#include "ui/headless/script_run.h"

namespace snakesim::app {

namespace {
struct ScriptArgs {
  std::string file, scenario, out, size = "1280x800", video;
  bool headless = false;
};

int Headless(const ScriptArgs& a, const Script& script) {
  ui::ScriptRunOptions o;
  if (std::sscanf(a.size.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 64 || o.height < 64)
    throw InputError("--size " + a.size + ": expected WxH, e.g. 1280x800");
  o.out_dir = a.out;
  const Scenario s = LoadScenario(ResolveScenarioPath(a.scenario.empty() ? script.scenario : a.scenario));
  Session session(s, RegisteredReferences(), SessionOptions::EveryStep());
  ui::UiState ui;
  ui.scenario_names = ListScenarios();
  std::unique_ptr<VideoWriter> video;
  if (!a.video.empty()) {
    video = std::make_unique<VideoWriter>(VideoOptions{a.video, o.width, o.height, 30.});
    o.video_frame = [&video](const std::vector<unsigned char>& px) { video->frame(px); };
  }
  const ui::ScriptRunResult r = ui::RunScriptHeadless(script, session, ui, o);
  if (video) {
    video->close();
    std::cout << fmt::format("wrote {} ({} frames at 30 fps)\n", a.video, video->frames());
  }
  for (const std::string& p : r.screenshots) std::cout << "wrote " << p << "\n";
  if (!r.error.empty()) {
    std::cerr << "snakesim: script: " << r.error << "\n";
    return 1;
  }
  if (!r.trace_path.empty()) std::cout << "wrote " << r.trace_path << " and " << r.metrics_path << "\n";
  std::cout << fmt::format("{}: {} frames, {} at t = {:.3f} s{}\n", script.file, r.frames, s.name,
                           session.sim().time(), session.sim().diverged() ? " (diverged)" : "");
  return session.sim().diverged() ? 3 : 0;
}
}  // namespace

Action AddScriptCommand(CLI::App& app) {
  auto a = std::make_shared<ScriptArgs>();
  CLI::App* c = app.add_subcommand("script", "Replay a scripted session (keys, clicks, gains, screenshots)");
  c->add_option("file", a->file, "Script file (format: ui/script.h)")->required()->check(CLI::ExistingFile);
  c->add_flag("--headless", a->headless, "Render offscreen (OSMesa) instead of opening a window");
  c->add_option("--scenario", a->scenario, "Scenario (default: the script's 'scenario' line, else default)");
  c->add_option("--out", a->out, "Directory for screenshots and the final trace.csv + metrics.json");
  c->add_option("--size", a->size, "Frame size WxH")->capture_default_str();
  c->add_option("--video", a->video, "Also write the frames as a video (headless, 30 fps; needs ffmpeg)");
  return [c, a]() -> int {
    if (!c->parsed()) return -1;
    const Script script = LoadScript(a->file);
    if (!a->video.empty() && FindFfmpeg().empty())
      throw InputError(
          "--video " + a->video +
          ": the ffmpeg program is not on PATH (install the Debian package 'ffmpeg'; scripts/setup.sh "
          "does)");
    if (a->headless || !a->video.empty()) return Headless(*a, script);
    GuiOptions g;
    g.scenario = a->scenario.empty() ? script.scenario : a->scenario;
    g.script = a->file;
    g.out_dir = a->out;
    if (std::sscanf(a->size.c_str(), "%dx%d", &g.width, &g.height) != 2)
      throw InputError("--size " + a->size + ": expected WxH");
    std::string why;
    const int rc = RunWindow(g, &why);
    if (rc != kNoDisplay) return rc;
    std::cout << "snakesim: no display (" << why << "); replaying the script headless\n";
    return Headless(*a, script);
  };
}

}  // namespace snakesim::app
