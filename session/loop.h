#pragma once
// One frame of the app's loop after the UI has drawn: apply the posted requests, then advance the run by
// the frame's wall time × the speed in fixed control steps, within a wall-time budget. Shared by the
// window and the headless renderer, and plain C++ (tests call it).
#include "session/front_end.h"
#include "session/requests.h"
#include "session/session.h"

namespace snakesim {

// real_dt: wall time since the last frame [s] (capped, so that a stalled window does not jump ahead).
// budget_s: wall time the stepping may take; < 0 picks half the frame within [4, 25] ms, and infinity
// makes the run deterministic (scripted sessions: every frame advances exactly real_dt × speed).
void AdvanceFrame(FrontEnd& ui, Session& session, RequestQueue& queue, double real_dt, double budget_s = -1.);

}  // namespace snakesim
