#pragma once
// Input logic that needs no window: what a click, a drag or a key does, as requests on a Session. The
// viewport and the key handler call these; tests call them with synthetic input.
#include <Eigen/Core>
#include <vector>

#include "session/requests.h"
#include "session/scene.h"
#include "session/session.h"
#include "session/steering.h"
#include "session/view_transform.h"
#include "sim/world.h"

namespace snakesim {

// Joint positions of the current true state on screen (same order as SnakeGeometry::joints).
std::vector<Eigen::Vector2d> JointScreenPositions(const ViewTransform& view, const Session& s);
// Index of the joint nearest the screen point within radius_px, or −1.
int JointUnderPoint(const ViewTransform& view, const std::vector<Eigen::Vector2d>& joints_world,
                    const Eigen::Vector2d& screen, double radius_px);
// Pick radius around a joint's dot [px]: generous at low zoom so that joints stay clickable.
double JointPickRadius(const ViewTransform& view, double content_scale);

// A click (press and release without a drag) at a screen point: toggles the joint under it, if any, failing
// it as `as` (the joints table's "fail as").
bool ClickAt(const ViewTransform& view, const Session& s, const Eigen::Vector2d& screen, double content_scale,
             RequestQueue& q, const FailureSpec& as = {});
// Drop or drag the steering target at a screen point (switches to the operator reference if needed).
void TargetAt(const ViewTransform& view, const Eigen::Vector2d& screen, RequestQueue& q);

// Drag the robot (Ctrl + left-drag, session/requests.h SetDrag): grab the link under a screen point (within
// radius_px of its segment) at that point, and pull it towards the cursor. GrabLinkAt returns false (and
// posts nothing) when no link is there; DragTo moves the target of the drag in force; ReleaseDragAt lets go.
bool GrabLinkAt(const ViewTransform& view, const Session& s, const Eigen::Vector2d& screen, double radius_px,
                RequestQueue& q);
void DragTo(const ViewTransform& view, const Session& s, const Eigen::Vector2d& screen, RequestQueue& q);
void ReleaseDragAt(RequestQueue& q);

// The obstacle tool (session/requests.h AddObstacle …): the obstacle a click-drag from world point a to b
// makes (circle: centre a, radius |b − a|; box: the axis-aligned box with corners a and b), and the index of
// the topmost obstacle containing a world point (within slack [m]), or −1.
Obstacle ObstacleFromDrag(Obstacle::Type type, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
// Those not present at t (ObstacleActive) are skipped.
int ObstacleUnderPoint(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& world, double slack,
                       double t);

// One frame of live steering from held keys and the gamepad: takes over from a scripted reference when a
// steering key is pressed (the operator reference restarts at the head, at the current reference speed)
// and posts the new operator command while the keys or the stick act.
void SteerFrame(const SteerKeys& keys, const GamepadInput& pad, double dt, const SteeringLimits& limits,
                SteeringState& state, const Session& s, RequestQueue& q);

}  // namespace snakesim
