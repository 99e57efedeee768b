#pragma once
// UI logic that needs no window: what a click, a drag or a key does, as requests on a Session. The
// viewport and the key handler call these; tests call them with synthetic input.
#include <Eigen/Core>
#include <vector>

#include "ui/requests.h"
#include "ui/scene.h"
#include "ui/session.h"
#include "ui/steering.h"
#include "ui/ui_state.h"
#include "ui/view_transform.h"

namespace snakesim::ui {

// Joint positions of the current true state on screen (same order as SnakeGeometry::joints).
std::vector<Eigen::Vector2d> JointScreenPositions(const ViewTransform& view, const Session& s);
// Index of the joint nearest the screen point within radius_px, or −1.
int JointUnderPoint(const ViewTransform& view, const std::vector<Eigen::Vector2d>& joints_world,
                    const Eigen::Vector2d& screen, double radius_px);
// Pick radius around a joint's dot [px]: generous at low zoom so that joints stay clickable.
double JointPickRadius(const ViewTransform& view, double content_scale);

// A click (press and release without a drag) at a screen point: toggles the joint under it, if any.
bool ClickAt(const ViewTransform& view, const Session& s, const Eigen::Vector2d& screen, double content_scale,
             RequestQueue& q);
// Drop or drag the steering target at a screen point (switches to the operator reference if needed).
void TargetAt(const ViewTransform& view, const Eigen::Vector2d& screen, RequestQueue& q);

// One frame of live steering from held keys and the gamepad: takes over from a scripted reference when a
// steering key is pressed (the operator reference restarts at the head, at the current reference speed)
// and posts the new operator command while the keys or the stick act.
void SteerFrame(const SteerKeys& keys, const GamepadInput& pad, double dt, const SteeringLimits& limits,
                SteeringState& state, const Session& s, RequestQueue& q);

// Where the robot's view should go: the visible part of the display not covered by panels at its edges.
void ViewArea(const UiState& ui, Eigen::Vector2d* lo, Eigen::Vector2d* hi);
// Follow the head or fit the robot and its reference, as the view options ask.
void UpdateView(UiState& ui, const Session& s);

}  // namespace snakesim::ui
