#pragma once
// Where the robot's view goes: the part of the display that the panels at its edges leave free, and the
// view following or fitting the robot there.
#include <Eigen/Core>

#include "session/session.h"
#include "ui/ui_state.h"

namespace snakesim::ui {

// The visible part of the display not covered by panels at its edges.
void ViewArea(const UiState& ui, Eigen::Vector2d* lo, Eigen::Vector2d* hi);
// Follow the head or fit the robot and its reference, as the view options ask.
void UpdateView(UiState& ui, const Session& s);

}  // namespace snakesim::ui
