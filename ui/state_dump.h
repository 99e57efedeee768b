#pragma once
// A JSON snapshot of the session and the UI (`snakesim gui --dump-state FILE`): what an end-to-end test
// checks — time, head and reference poses, the reference mode and operator command, failed joints and
// where each joint is on screen (window pixels, to click it).
#include <string>

#include "ui/session.h"
#include "ui/ui_state.h"

namespace snakesim::ui {

std::string StateJson(const UiState& ui, const Session& s, double framebuffer_scale = 1.);

}  // namespace snakesim::ui
