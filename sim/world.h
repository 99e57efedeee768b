#pragma once
// The world around the robot on the Box2D plant: static obstacles and the friction of link contacts.
//
//   circle: centre (x, y), radius r;  box: centre (x, y), size w × h, rotated by angle (a wall is a long
//   box). Metres and radians, world frame (model.md). Ground friction (robot.h) acts on the links as before;
//   a link touching an obstacle or another link gets Box2D's contact impulses with Coulomb friction μ_c
//   (contact_friction) between the shapes. The contact force on link i over a plant step is ‖Σ_k P_k‖ / dt,
//   the norm of the sum of its contacts' normal and tangent impulses P_k (ContactForces in box2d_plant.h).
//
// The analytic model (paper eqs. 1-5) has no contacts: a scenario with obstacles on the model plant is
// refused.
#include <string>
#include <limits>
#include <vector>

namespace snakesim {

struct Obstacle {
  enum class Type { kCircle, kBox };
  Type type = Type::kCircle;
  double x = 0., y = 0.;   // centre [m]
  double r = 0.1;          // circle radius [m]
  double w = 1., h = 0.1;  // box width (along its x axis) and height [m]
  double angle = 0.;       // box rotation [rad]
  // Present over [from, until) of simulated time [s] (an obstacle added or deleted during a session,
  // world.obstacles[].from / .until): the Simulation adds and removes it at the first control step there.
  double from = 0.;
  double until = std::numeric_limits<double>::infinity();
};

inline bool ObstacleActive(const Obstacle& o, double t) { return t >= o.from && t < o.until; }
// Whether any obstacle comes or goes during a run (then the Simulation follows the times step by step).
inline bool AnyTimedObstacle(const std::vector<Obstacle>& obstacles) {
  for (const Obstacle& o : obstacles)
    if (o.from > 0. || o.until < std::numeric_limits<double>::infinity()) return true;
  return false;
}
// Those present at t, in order.
std::vector<Obstacle> ActiveObstacles(const std::vector<Obstacle>& obstacles, double t);

struct WorldSpec {
  std::vector<Obstacle> obstacles;
  double contact_friction = 0.3;  // μ_c between links and obstacles and between links
};

const char* ToString(Obstacle::Type t);  // "circle", "box" (the scenario file's names)
// "" or a message naming world.obstacles[k] and the offending field.
std::string ValidateWorld(const WorldSpec& w);

}  // namespace snakesim
