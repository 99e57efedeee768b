#include "ui/headless/script_run.h"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "session/loop.h"
#include "ui/headless/renderer.h"
#include "ui/screenshot.h"

namespace snakesim::ui {

std::string ResolveOutput(const std::string& dir, const std::string& path) {
  if (dir.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(dir) / path).string();
}

ScriptRunResult RunScriptHeadless(const Script& script, Session& s, UiState& ui, const ScriptRunOptions& o) {
  ScriptRunResult res;
  HeadlessRenderer r(o.width, o.height, o.scale);
  if (!r.ok()) {
    res.error = r.error();
    return res;
  }
  ScriptPlayer player(script);
  RequestQueue q;
  constexpr double kUnlimited = std::numeric_limits<double>::infinity();
  for (double t = 0.; !player.done(t); t = ++res.frames * ScriptPlayer::kFrame) {
    player.before_frame(t, r.io(), ui, s, q);
    const std::vector<std::string> shots = player.take_screenshots();
    const bool video = o.video_frame && res.frames % std::max(1, o.video_every) == 0;
    r.frame(ui, s, q, FrameInput{ScriptPlayer::kFrame, {}}, !shots.empty() || video);
    if (video) o.video_frame(r.pixels());
    for (const std::string& shot : shots) {
      const std::string path = ResolveOutput(o.out_dir, shot);
      const std::string e = WritePng(path, r.pixels(), r.width(), r.height());
      if (!e.empty()) {
        res.error = e;
        return res;
      }
      res.screenshots.push_back(path);
    }
    AdvanceFrame(ui, s, q, ScriptPlayer::kFrame, kUnlimited);
  }
  if (!o.out_dir.empty()) res.error = s.export_to(o.out_dir, &res.trace_path, &res.metrics_path);
  return res;
}

}  // namespace snakesim::ui
