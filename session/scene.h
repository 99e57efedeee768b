#pragma once
// What the viewport shows, described as data in world coordinates [m] (the way Box2D's core declares b2Draw
// and leaves drawing to the app): the engine says what is there, ui/scene_draw.cpp says how it looks
// (colours, widths, pixel sizes) and adds what belongs to the view (grid, scale bar, the joint under the
// cursor).
//
// The snake's geometry (model.md "Bodies and frames"):
//   link i spans from its tail end p_i − l e(θ_i) to its head end p_i + l e(θ_i);
//   joint i (0-based, between links i and i+1) sits at link i's tail end; the head point is p_h.
#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "session/history.h"
#include "sim/robot.h"
#include "sim/simulation.h"
#include "sim/state.h"
#include "sim/world.h"

namespace snakesim {

struct LinkSegment {
  Eigen::Vector2d tail, head;
  double theta;
};

struct SnakeGeometry {
  std::vector<LinkSegment> links;       // head link first
  std::vector<Eigen::Vector2d> joints;  // n − 1
  Eigen::Vector2d head = Eigen::Vector2d::Zero();
  double heading = 0.;     // θ_1
  Eigen::Vector2d lo, hi;  // bounding box of the links
};

SnakeGeometry SnakeGeometryOf(const RobotParams& robot, const State& x);

class Session;

// What to include (the view options of the front end).
struct SceneOptions {
  bool trail = true;            // the head's path over the last trail_seconds
  bool reference = true;        // w^r behind (over trail_seconds), ahead (ahead_seconds) and its pose now
  bool ghost = true;            // the estimate, when the estimator is not the truth
  bool friction = false;        // each link's ground friction force
  double trail_seconds = 30.;   // [s]
  double ahead_seconds = 10.;   // [s]
  double friction_scale = 0.2;  // arrow length per newton [m/N]
  int ahead_samples = 120;      // points of the reference ahead
  std::size_t max_path_points = 3000;  // the trail and the reference behind are thinned to about this many
  // A past instant from the record (session/timeline.h) instead of now: the body, failures, estimate and
  // reference of that row; the trail up to it, and the reference ahead as it was recorded after it.
  const TraceRow* at = nullptr;
  const History* history = nullptr;  // the trail's and reference's samples instead of s.history() (a window
                                     // of the record: session/record_history.h)
};

struct Scene {
  std::vector<Eigen::Vector2d> trail;             // head positions, oldest first (empty: not shown)
  std::vector<Eigen::Vector2d> reference_behind;  // w^r's positions over the same times
  std::vector<Eigen::Vector2d> reference_ahead;   // w^r over [t, t + ahead_seconds]
  std::optional<Eigen::Vector3d> reference_pose;  // w^r(t) [x, y, θ], once a step has run
  std::optional<Eigen::Vector2d> target;          // the operator's steering target
  SnakeGeometry body;                             // the true state
  std::vector<bool> failed;                       // per joint, counting requests not yet applied
  std::vector<int> fault;                         // per joint: 0, or FaultCode of its mode (sim/simulation.h)
  // Per joint: the controller is told it failed (= failed with the oracle; the detector's declarations with
  // diagnosis.detector residual): a failed joint not known is an undetected failure, a known joint not
  // failed a false alarm.
  std::vector<bool> known;
  std::optional<SnakeGeometry> ghost;                                 // the estimate the controller used
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> friction;  // per link: centre, centre + scale F
  std::vector<Obstacle> obstacles;  // the world's static shapes (sim/world.h), by their index in the world
  std::vector<char> obstacle_present;  // per obstacle: there at the instant shown ([from, until))
  std::vector<bool> in_contact;     // per link: touched an obstacle or another link during the last step
  // The drag (Session::drag): from the grabbed point of the link to the target it is pulled to (now only).
  std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> drag;
};

Scene DescribeScene(const Session& s, const SceneOptions& o);

}  // namespace snakesim
