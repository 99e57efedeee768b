#include "session/loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

namespace snakesim {

void FrontEnd::log(const std::string& text) {
  messages.push_back({text, wall_time});
  while (messages.size() > 50) messages.pop_front();
}

void AdvanceFrame(FrontEnd& ui, Session& session, RequestQueue& queue, double real_dt, double budget_s) {
  const bool was_diverged = session.sim().diverged();
  for (const std::string& m : ApplyRequests(session, queue)) ui.log(m);
  if (was_diverged && !session.sim().diverged()) ui.run.diverged_noted = false;  // reset or rebuilt
  real_dt = std::clamp(real_dt, 0., 0.1);
  ui.wall_time += real_dt;
  const double a = 1. - std::exp(-real_dt / 0.5);  // 0.5 s smoothing
  RunState& r = ui.run;
  if (real_dt > 0.) {
    r.fps += a * (1. / real_dt - r.fps);
    r.frame_ms += a * (1e3 * real_dt - r.frame_ms);
  }
  if (session.sim().diverged()) {
    if (!r.diverged_noted) {
      const std::string msg = "simulation diverged: " + session.sim().divergence_message() + "; paused";
      ui.log(msg);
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
  const double budget = budget_s >= 0. ? budget_s : std::clamp(0.5 * real_dt, 0.004, 0.025);
  const auto t0 = std::chrono::steady_clock::now();
  const AdvanceResult res = session.advance(real_dt * r.speed, budget);
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.sim_ms += a * (1e3 * spent - r.sim_ms);
  if (real_dt > 0.) r.rtf += a * (res.sim_seconds / real_dt - r.rtf);
  r.lagging += a * ((res.limited ? 1. : 0.) - r.lagging);
  if (res.diverged) AdvanceFrame(ui, session, queue, 0.);  // note it and pause
}

}  // namespace snakesim
