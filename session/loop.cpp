#include "session/loop.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iostream>
#include <limits>
#include <thread>
#include <variant>

#include "sim/failures.h"

namespace snakesim {

void FrontEnd::log(const std::string& text, bool error) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char clock[16];
  std::strftime(clock, sizeof clock, "%H:%M:%S", &tm);
  messages.push_back({text, wall_time, sim_time, clock, error});
  while (messages.size() > 200) messages.pop_front();
}

std::string FrontEnd::Stamped(const Message& m) {
  return fmt::format("[{}  t = {:.3f} s] {}", m.clock, m.sim_time, m.text);
}

namespace {

bool Resets(const Request& r) {
  return std::holds_alternative<ResetRun>(r) || std::holds_alternative<RebuildRun>(r);
}

// Before the first reset or rebuild of a session longer than keep_after_s: an export of it into keep_dir.
void KeepOldSession(const FrontEnd& ui, const Session& session, RequestQueue& queue) {
  if (ui.keep_dir.empty() || session.sim().time() <= ui.keep_after_s) return;
  const auto it = std::find_if(queue.items.begin(), queue.items.end(), Resets);
  if (it == queue.items.end()) return;
  ExportSession e{ui.keep_dir, true, "before-reset"};
  queue.items.insert(it, e);
}

// The frame rate and frame time, smoothed over 0.5 s; returns the smoothing factor.
double UpdateFrameStats(FrontEnd& ui, double real_dt) {
  ui.wall_time += real_dt;
  const double a = 1. - std::exp(-real_dt / 0.5);
  RunState& r = ui.run;
  if (real_dt > 0.) {
    r.fps += a * (1. / real_dt - r.fps);
    r.frame_ms += a * (1e3 * real_dt - r.frame_ms);
  }
  return a;
}

// While a resume runs (session/resume.h) the requests wait, but Cancel; when it is done, its result.
bool WhileResuming(FrontEnd& ui, Session& session, RequestQueue& queue, double real_dt) {
  if (!session.resuming()) return false;
  const auto t0 = std::chrono::steady_clock::now();
  ui.run.resume_frame_ms_max = std::max(ui.run.resume_frame_ms_max, 1e3 * real_dt);
  ++ui.run.resume_frames;
  const auto cancel = [](const Request& r) { return std::holds_alternative<CancelResume>(r); };
  if (std::any_of(queue.items.begin(), queue.items.end(), cancel)) {
    session.cancel_resume();
    queue.items.erase(std::remove_if(queue.items.begin(), queue.items.end(), cancel), queue.items.end());
  }
  const std::string m = session.poll_resume();
  if (!m.empty()) {
    ui.log(m, IsErrorMessage(m));
    ui.sim_time = session.sim().time();
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ui.run.resume_block_ms_max = std::max(ui.run.resume_block_ms_max, ms);
  return session.resuming();
}

// The detector's declarations since the last frame, into the log (session/diagnosis_events.h); a reset or a
// resume that dropped some starts again from what is left.
void LogDiagnosisEvents(FrontEnd& ui, const Session& s) {
  const std::vector<DiagnosisEvent>& ev = s.diagnosis_events();
  ui.diagnosis_logged = std::min(ui.diagnosis_logged, ev.size());
  for (; ui.diagnosis_logged < ev.size(); ++ui.diagnosis_logged) {
    const DiagnosisEvent& e = ev[ui.diagnosis_logged];
    const char* mode = e.mode > 0 ? ToString(static_cast<FailureMode>(e.mode - 1)) : "failed";
    if (e.false_alarm)
      ui.log(fmt::format("detector: joint {} declared {} at t = {:.3f} s: a false alarm (it has not failed)",
                         e.joint + 1, mode, e.t),
             true);
    else
      ui.log(fmt::format("detector: joint {} declared {} at t = {:.3f} s, {:.3f} s after it failed",
                         e.joint + 1, mode, e.t, e.delay));
  }
}

}  // namespace

void AdvanceFrame(FrontEnd& ui, Session& session, RequestQueue& queue, double real_dt, double budget_s) {
  LogDiagnosisEvents(ui, session);
  if (WhileResuming(ui, session, queue, real_dt)) {
    if (std::isinf(budget_s)) {
      // A script or the soak: deterministic, so the frame waits for the resume.
      while (session.resuming()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        WhileResuming(ui, session, queue, 0.);
      }
    } else {
      UpdateFrameStats(ui, std::clamp(real_dt, 0., 0.1));
      ui.run.rtf = 0.;
      return;
    }
  }
  const bool was_diverged = session.sim().diverged();
  ui.sim_time = session.sim().time();
  KeepOldSession(ui, session, queue);
  const auto applied0 = std::chrono::steady_clock::now();
  for (const std::string& m : ApplyRequests(session, queue)) {
    ui.log(m, IsErrorMessage(m));
    ui.sim_time = session.sim().time();
  }
  if (session.resuming()) {  // a resume began: its frames are timed from here, the run waits for it
    ui.run.resume_frame_ms_max = 0.;
    ui.run.resume_block_ms_max =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - applied0).count();
    ui.run.resume_frames = 0;
    UpdateFrameStats(ui, std::clamp(real_dt, 0., 0.1));
    return;
  }
  if (session.sim().time() < session.scenario().duration) ui.duration_noted = false;
  if (was_diverged && !session.sim().diverged()) ui.run.diverged_noted = false;  // reset or rebuilt
  real_dt = std::clamp(real_dt, 0., 0.1);
  const double a = UpdateFrameStats(ui, real_dt);
  RunState& r = ui.run;
  if (ui.timeline.replay) {  // a recorded trace: playing moves the instant shown, nothing is simulated
    if (r.playing) ScrubBy(ui.timeline, session, real_dt * r.speed);
    if (r.playing && ui.timeline.row >= session.rows() - 1) r.playing = false;
    ui.sim_time = ShownTime(ui.timeline, session);
    return;
  }
  if (session.sim().diverged()) {
    if (!r.diverged_noted) {
      const std::string msg = "simulation diverged: " + session.sim().divergence_message() + "; paused";
      ui.log(msg, true);
      std::cerr << "snakesim: " << msg << "\n";
      r.diverged_noted = true;
    }
    r.playing = false;
    r.rtf = 0.;
    return;
  }
  if (!r.playing) {
    r.rtf += a * (0. - r.rtf);
    r.lagging = 0.;
    return;
  }
  // Stepping may use half the frame, within [4, 25] ms: the frame rate stays usable at high speeds.
  double budget = budget_s >= 0. ? budget_s : std::clamp(0.5 * real_dt, 0.004, 0.025);
  double want = real_dt * r.speed;
  if (ui.fixed_sim_step > 0.) {  // a video: the frame's share of simulated time, all of it
    want = ui.fixed_sim_step;
    budget = std::numeric_limits<double>::infinity();
  }
  const auto t0 = std::chrono::steady_clock::now();
  const AdvanceResult res = session.advance(want, budget);
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.sim_ms += a * (1e3 * spent - r.sim_ms);
  if (real_dt > 0.) r.rtf += a * (res.sim_seconds / real_dt - r.rtf);
  r.lagging += a * ((res.limited ? 1. : 0.) - r.lagging);
  ui.sim_time = session.sim().time();
  if (!ui.duration_noted && ui.sim_time >= session.scenario().duration) {
    ui.duration_noted = true;
    ui.log(fmt::format("t passed the scenario's duration ({:.1f} s): the run goes on until paused or reset",
                       session.scenario().duration));
  }
  if (res.diverged) AdvanceFrame(ui, session, queue, 0.);  // note it and pause
}

}  // namespace snakesim
