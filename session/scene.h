#pragma once
// The snake's drawable geometry in world coordinates (model.md "Bodies and frames"):
//   link i spans from its tail end p_i − l e(θ_i) to its head end p_i + l e(θ_i);
//   joint i (0-based, between links i and i+1) sits at link i's tail end; the head point is p_h.
#include <Eigen/Core>
#include <vector>

#include "sim/robot.h"
#include "sim/state.h"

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

}  // namespace snakesim
