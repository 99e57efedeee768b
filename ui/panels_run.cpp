// Keys, the run-control toolbar and the status banners.
#include <imgui.h>
#include <imgui_internal.h>  // ClearActiveID: Tab leaves a field

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "session/commands.h"
#include "session/keys.h"
#include "session/resume.h"
#include "session/status.h"
#include "session/timeline.h"
#include "ui/panels.h"
#include "ui/view_update.h"

namespace snakesim::ui {

namespace {
bool Pressed(int k) { return ImGui::IsKeyPressed(k, false); }
bool Repeated(int k) { return ImGui::IsKeyPressed(k, true); }
bool Down(int k) { return ImGui::IsKeyDown(k); }

void Remember(ScreenRect* r) {
  const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
  *r = {p.x, p.y, s.x, s.y};
}
}  // namespace

void HandleKeys(UiState& ui, const Session& s, RequestQueue& q, const GamepadInput& pad, double dt) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) {
    // A field is being edited: its keys are text. Enter and Esc leave it (ImGui), and so does Tab (the
    // app unmaps Tab from ImGui's tabbing, so it never moves the keyboard into the next field).
    if (Pressed(key::kTab)) ImGui::ClearActiveID();
    SteerFrame({}, pad, dt, ui.steering, ui.steering_state, s, q);
    return;
  }
  if (Pressed(key::kF1)) ui.show_help = !ui.show_help;
  if (Pressed(key::kEscape)) ui.show_help = false;
  if (Pressed(key::kF12)) ui.screenshot_requested = true;
  // Del (or Backspace) deletes the obstacle selected with the obstacle tool (ui/panels_world.cpp).
  if ((Pressed(key::kDelete) || Pressed(key::kBackspace)) && ui.obstacle_tool != ObstacleTool::kNone &&
      ui.selected_obstacle >= 0 &&
      ui.selected_obstacle < static_cast<int>(s.scenario().plant.world.obstacles.size())) {
    q.post(RemoveObstacle{ui.selected_obstacle});
    ui.selected_obstacle = -1;
  }
  if (io.KeyCtrl) {
    if (Pressed(key::kQ)) ui.quit_requested = true;
    if (Pressed(key::kE)) q.post(ExportSession{ui.export_dir, true, "session", ui.export_trace});
    if (Pressed(key::kS)) q.post(SaveScenario{ui.export_dir});  // File -> Save scenario
    return;                                                     // Ctrl+letter is never a plain shortcut
  }
  const bool scrubbed = !ui.timeline.live();
  if (Pressed(key::kSpace) && !s.sim().diverged()) {
    ui.run.playing = !ui.run.playing;
    if (!ui.timeline.replay) ui.timeline.row = -1;  // playing goes back to the live run
  }
  // N steps, and repeats while held (ImGui's key repeat); Shift+N steps 100 ms. On a scrubbed timeline it
  // moves the instant shown forward instead.
  if ((Repeated(key::kN) || Repeated(key::kPeriod)) && !ui.run.playing) {
    if (scrubbed)
      ScrubBy(ui.timeline, s, io.KeyShift ? 0.1 : std::max(ui.step_seconds, s.control_dt()));
    else
      q.post(StepOnce{io.KeyShift ? 0.1 : ui.step_seconds});
  }
  // The timeline while paused: ← / → go back / forward 0.1 s (Shift: 1 s) through the record, G resumes the
  // run from the instant shown (resimulated from t = 0: session/timeline.h).
  if (!ui.run.playing) {
    const double by = io.KeyShift ? 1. : 0.1;
    if (Repeated(key::kLeft)) ScrubBy(ui.timeline, s, -by);
    if (Repeated(key::kRight)) ScrubBy(ui.timeline, s, by);
    if (Pressed(key::kG) && !ui.timeline.live() && !ui.timeline.replay)
      q.post(ResumeFrom{ui.timeline.row, true});
  }
  if (Pressed(key::kR) || pad.reset) {
    if (ui.timeline.replay)
      ui.timeline.row = 0;  // a replay has no run to reset: back to its start
    else
      q.post(ResetRun{});
  }
  if (Pressed(key::kLeftBracket)) ui.run.speed = std::max(0.05, ui.run.speed * 0.5);
  if (Pressed(key::kRightBracket)) ui.run.speed = std::min(20., ui.run.speed * 2.);
  if (Pressed(key::kF)) ui.view_options.follow_head = !ui.view_options.follow_head;
  if (Pressed(key::kC) || Pressed(key::kHome)) ui.fit_requested = true;
  if (Pressed(key::kTab)) ui.show_controls = !ui.show_controls;
  if (Pressed(key::kP)) ui.show_plots = !ui.show_plots;
  if (Pressed(key::kL)) ui.layout.reset_requested = true;
  if (Pressed(key::kV)) ui.record_toggle_requested = true;
  if (Pressed(key::kT)) q.post(ClearTarget{});
  if (Pressed(key::kO)) {
    if (s.reference_mode() == ReferenceMode::kOperator)
      q.post(UseScripted{s.scripted_source()});
    else
      q.post(UseOperator{s.operator_command()});
  }
  const int joints = s.scenario().robot.n - 1;
  for (int k = key::k1; k <= key::k9; ++k)
    if (Pressed(k) && k - key::k1 < joints) q.post(ToggleJoint{k - key::k1, ui.fail_as});
  if (pad.start && !s.sim().diverged()) ui.run.playing = !ui.run.playing;
  SteerKeys keys;
  keys.forward = Down(key::kW) || Down(key::kUp);
  keys.back = Down(key::kS) || Down(key::kDown);
  keys.left = Down(key::kA) || (ui.run.playing && Down(key::kLeft));  // paused, ← / → scrub
  keys.right = Down(key::kD) || (ui.run.playing && Down(key::kRight));
  keys.stop = Pressed(key::kX) || pad.stop;
  SteerFrame(keys, pad, dt, ui.steering, ui.steering_state, s, q);
  if (ui.run.playing && !ui.timeline.replay) ui.timeline.row = -1;
  SyncTimeline(ui.timeline, s);
}

void DrawToolbar(UiState& ui, const Session& s, RequestQueue& q) {
  if (!ui.show_toolbar) {
    ui.toolbar_rect = {};
    return;
  }
  const ImGuiIO& io = ImGui::GetIO();
  const float right = ui.show_controls && ui.controls_rect.w > 0 ? ui.controls_rect.x : io.DisplaySize.x;
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(std::max(200.f, right), 0));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("##toolbar", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing);
  Remember(&ui.toolbar_rect);
  const bool diverged = s.sim().diverged();
  ImGui::BeginDisabled(diverged);
  if (ImGui::Button(ui.run.playing ? "Pause" : " Play ", ImVec2(ImGui::GetFontSize() * 4.f, 0)))
    ui.run.playing = !ui.run.playing;
  RememberWidget(ui, "toolbar.play");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(ui.run.playing || diverged);
  if (ImGui::Button("Step")) q.post(StepOnce{ui.step_seconds});
  RememberWidget(ui, "toolbar.step");
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Reset")) {
    if (ui.timeline.replay)
      ui.timeline.row = 0;
    else
      q.post(ResetRun{});
  }
  RememberWidget(ui, "toolbar.reset");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 9.f);
  const double lo = 0.05, hi = 20.;
  ImGui::SliderScalar("##speed", ImGuiDataType_Double, &ui.run.speed, &lo, &hi, "speed %.2fx",
                      ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("sim seconds per wall second ([ and ] halve and double it)");
  ImGui::SameLine();
  if (ImGui::SmallButton("1x")) ui.run.speed = 1.;
  if (!ui.rendered) {  // the window records; a rendered picture has nothing to record
    ImGui::SameLine();
    if (ui.recording) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.75f, 0.15f, 0.15f, 1.f));
    if (ImGui::SmallButton(ui.recording ? "stop rec" : "rec")) ui.record_toggle_requested = true;
    if (ui.recording) ImGui::PopStyleColor();
    RememberWidget(ui, "toolbar.record");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("V: record the window as a video (MP4 in the export folder)");
  }
  // The rest wraps onto a second line rather than run past the window's edge (an 800 px window).
  const float gap = ImGui::GetFontSize() * 1.2f;
  const float right_edge = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  auto next = [&](const char* text) {
    if (ImGui::GetItemRectMax().x + gap + ImGui::CalcTextSize(text).x <= right_edge) ImGui::SameLine(0, gap);
  };
  // The timeline: the instant shown, from 0 to now; dragging it pauses and shows the record at that time.
  // (Next to the speed, or on the next line in a narrow window.)
  const float slider_w = ImGui::GetFontSize() * 10.f;
  if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + slider_w <=
      ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x)
    ImGui::SameLine();
  ImGui::SetNextItemWidth(slider_w);
  double shown = ShownTime(ui.timeline, s);
  const double end = ui.timeline.replay ? RecordEndTime(s) : s.sim().time();
  const double t0 = 0., t1 = std::max(end, 1e-9);
  if (ImGui::SliderScalar("##timeline", ImGuiDataType_Double, &shown, &t0, &t1, "t %.2f s",
                          ImGuiSliderFlags_AlwaysClamp) &&
      s.rows() > 0) {
    ui.run.playing = false;
    ui.timeline.row = shown >= end && !ui.timeline.replay ? -1 : RecordRowAtTime(s, shown);
    SyncTimeline(ui.timeline, s);
  }
  RememberWidget(ui, "toolbar.timeline");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the timeline: drag to show a past instant (paused: <- / -> step 0.1 s, Shift 1 s)");
  if (!ui.timeline.live() && !ui.timeline.replay) {
    ImGui::SameLine();
    ImGui::BeginDisabled(s.resuming());
    if (ImGui::SmallButton("resume from here")) q.post(ResumeFrom{ui.timeline.row, true});
    ImGui::EndDisabled();
    RememberWidget(ui, "toolbar.resume");
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip(
          "G: continue the run from this instant (resimulated from the keyframe before it; the rest is "
          "dropped)");
    ImGui::SameLine();
    if (ImGui::SmallButton("live")) ui.timeline.row = -1;
    RememberWidget(ui, "toolbar.live");
  }
  char buf[96];
  if (ui.timeline.live())
    std::snprintf(buf, sizeof buf, "t = %8.3f s", s.sim().time());
  else
    std::snprintf(buf, sizeof buf, "t = %8.3f s of %.3f s%s", ui.timeline.shown->t, end,
                  ui.timeline.replay ? " (replay)" : "");
  next(buf);
  ImGui::TextUnformatted(buf);
  const bool lagging = Lagging(ui);
  if (lagging) {
    std::snprintf(buf, sizeof buf, "%.2fx real time (asked %.2fx)", ui.run.rtf, ui.run.speed);
    next(buf);
    ImGui::TextColored(ImVec4(1.f, 0.75f, 0.2f, 1.f), "%s", buf);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("This machine cannot step the simulation at the requested speed: it runs slower.");
  } else if (ui.timeline.replay) {  // nothing is simulated: the playback speed of the recorded trace
    std::snprintf(buf, sizeof buf, ui.run.playing ? "replay at %.2fx" : "replay, paused (%.2fx)",
                  ui.run.speed);
    next(buf);
    ImGui::TextUnformatted(buf);
  } else {
    std::snprintf(buf, sizeof buf, "%.2fx real time", ui.run.playing ? ui.run.rtf : 0.);
    next(buf);
    ImGui::TextUnformatted(buf);
  }
  // A rendered picture has no frame rate to show.
  if (ui.rendered)
    std::snprintf(buf, sizeof buf, "render");
  else
    std::snprintf(buf, sizeof buf, "%4.0f FPS  %5.1f ms", ui.run.fps, ui.run.frame_ms);
  next(buf);
  ImGui::TextDisabled("%s", buf);
  const char* help = "F1 help";
  const float w = ImGui::CalcTextSize(help).x;
  if (ImGui::GetItemRectMax().x + 2.f * gap + w <= right_edge) {
    ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - w);
    ImGui::TextDisabled("%s", help);
  }
  ImGui::End();
}

void DrawResumeProgress(UiState& ui, const Session& s, RequestQueue& q) {
  if (!s.resuming()) return;
  const ResumeProgress p = s.resume_progress();
  Eigen::Vector2d lo, hi;
  ViewArea(ui, &lo, &hi);
  const float fs = ImGui::GetFontSize();
  ImGui::SetNextWindowPos(
      ImVec2(static_cast<float>(0.5 * (lo.x() + hi.x())), static_cast<float>(lo.y()) + 4.f * fs),
      ImGuiCond_Always, ImVec2(0.5f, 0.f));
  ImGui::SetNextWindowSize(ImVec2(std::min(26.f * fs, static_cast<float>(hi.x() - lo.x())), 0.f));
  ImGui::Begin("Resuming##resume", nullptr,
               ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextWrapped("Resuming at t = %.3f s: resimulating from %s t = %.3f s", p.to_t,
                     p.from_keyframe ? "the keyframe at" : "the start,", p.from_t);
  const float frac = p.total > 0 ? static_cast<float>(p.done) / static_cast<float>(p.total) : 1.f;
  char label[64];
  std::snprintf(label, sizeof label, "%.0f %%", 100. * frac);
  ImGui::ProgressBar(frac, ImVec2(-1.f, 0.f), label);
  RememberWidget(ui, "resume.progress");
  ImGui::Text("%ld of %ld control steps, %.1f s left", p.done, p.total, p.eta_s);
  if (ImGui::Button("Cancel")) q.post(CancelResume{});
  RememberWidget(ui, "resume.cancel");
  ImGui::SameLine();
  ImGui::TextDisabled("(the run stays as it was)");
  ImGui::End();
}

void DrawStatus(UiState& ui, const Session& s) {
  Eigen::Vector2d lo, hi;
  ViewArea(ui, &lo, &hi);
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const float fs = ImGui::GetFontSize();
  float y = static_cast<float>(lo.y()) + 0.6f * fs;
  const float cx = static_cast<float>(0.5 * (lo.x() + hi.x()));
  // Wrapped to the view's width: a long message (a video's path) never runs over the panels.
  const float wrap = std::max(4.f * fs, static_cast<float>(hi.x() - lo.x()) - 2.6f * fs);
  auto banner = [&](const std::string& text, ImU32 bg) {
    const ImVec2 sz = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap);
    // Centred over the view, but never starting left of it (a long path in a narrow window).
    const float left = std::max(cx - 0.5f * sz.x - fs, static_cast<float>(lo.x()) + 0.3f * fs);
    const ImVec2 a(left, y), b(left + sz.x + 2.f * fs, y + sz.y + 0.8f * fs);
    dl->AddRectFilled(a, b, bg, 4.f);
    dl->AddText(ImGui::GetFont(), fs, ImVec2(a.x + fs, a.y + 0.4f * fs), IM_COL32(255, 255, 255, 255),
                text.c_str(), nullptr, wrap);
    y = b.y + 0.4f * fs;
  };
  for (const Banner& b : StatusBanners(ui, s)) {
    const ImU32 bg = b.kind == BannerKind::kError     ? IM_COL32(170, 30, 30, 235)
                     : b.kind == BannerKind::kPaused  ? IM_COL32(60, 65, 75, 220)
                     : b.kind == BannerKind::kLagging ? IM_COL32(150, 100, 10, 230)
                                                      : IM_COL32(40, 90, 140, 220);
    banner(b.text, bg);
  }
}

}  // namespace snakesim::ui
