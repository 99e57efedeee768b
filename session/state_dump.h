#pragma once
// A JSON snapshot of the session and the UI (`snakesim gui --dump-state FILE`): what an end-to-end test
// checks — time, head and reference poses, the reference mode and operator command, failed joints and
// where each joint is on screen (window pixels, to click it).
#include <string>

#include "session/front_end.h"
#include "session/session.h"

namespace snakesim {

std::string StateJson(const FrontEnd& ui, const Session& s);
// The same as "key value …" lines (for shell scripts: awk '$1 == "t" { print $2 }'):
//   t, steps, playing, diverged, head x y θ, reference x y θ, reference_mode, operator_speed,
//   operator_turn_rate, failed f_1 … f_{n−1}, hovered_joint k (1-based, 0 = none), joint k x y (window
//   pixels, one line per joint, 1-based), rows, fps, frame_ms, ui_ms, present_ms, sim_ms, rtf, …,
//   timeline_row (−1 live, else the record's row shown), shown_t [s], shown_head x y θ (that instant's head)
//   and head_exact x y θ (the live head to 9 decimals).
std::string StateText(const FrontEnd& ui, const Session& s);

}  // namespace snakesim
