#include "sim/world.h"

#include <cmath>
#include <sstream>

namespace snakesim {

const char* ToString(Obstacle::Type t) { return t == Obstacle::Type::kBox ? "box" : "circle"; }

std::vector<Obstacle> ActiveObstacles(const std::vector<Obstacle>& obstacles, double t) {
  std::vector<Obstacle> out;
  for (const Obstacle& o : obstacles)
    if (ObstacleActive(o, t)) out.push_back(o);
  return out;
}

std::string ValidateWorld(const WorldSpec& w) {
  std::ostringstream e;
  if (!std::isfinite(w.contact_friction) || w.contact_friction < 0.)
    return "world.contact_friction must be a finite number >= 0";
  // Box2D holds shapes in float: keep them within 100 km, as the head (sim/simulation.cpp).
  constexpr double kFar = 1e5;
  for (size_t k = 0; k < w.obstacles.size(); ++k) {
    const Obstacle& o = w.obstacles[k];
    const auto bad = [&](const char* field, double v) {
      e << "world.obstacles[" << k << "]." << field << " = " << v;
    };
    if (!std::isfinite(o.x) || std::abs(o.x) > kFar)
      bad("x", o.x), e << ": must be finite, |x| <= 1e5 m";
    else if (!std::isfinite(o.y) || std::abs(o.y) > kFar)
      bad("y", o.y), e << ": must be finite, |y| <= 1e5 m";
    else if (o.type == Obstacle::Type::kCircle && !(o.r > 0. && o.r <= kFar))
      bad("r", o.r), e << ": must be in (0, 1e5] m";
    else if (o.type == Obstacle::Type::kBox && !(o.w > 0. && o.w <= kFar))
      bad("w", o.w), e << ": must be in (0, 1e5] m";
    else if (o.type == Obstacle::Type::kBox && !(o.h > 0. && o.h <= kFar))
      bad("h", o.h), e << ": must be in (0, 1e5] m";
    else if (!std::isfinite(o.angle))
      bad("angle", o.angle), e << ": must be finite";
    else if (!(std::isfinite(o.from) && o.from >= 0.))
      bad("from", o.from), e << ": must be a finite time >= 0 s";
    else if (!(o.until > o.from))
      bad("until", o.until), e << ": must be after from (" << o.from << " s)";
    if (!e.str().empty()) return e.str();
  }
  return "";
}

}  // namespace snakesim
