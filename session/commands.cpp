#include "session/commands.h"

#include <algorithm>
#include <cmath>

namespace snakesim {

std::vector<Eigen::Vector2d> JointScreenPositions(const ViewTransform& view, const Session& s) {
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, s.sim().true_state());
  std::vector<Eigen::Vector2d> out;
  for (const auto& j : g.joints) out.push_back(view.to_screen(j));
  return out;
}

int JointUnderPoint(const ViewTransform& view, const std::vector<Eigen::Vector2d>& joints_world,
                    const Eigen::Vector2d& screen, double radius_px) {
  int best = -1;
  double best_d = radius_px;
  for (std::size_t i = 0; i < joints_world.size(); ++i) {
    const double d = (view.to_screen(joints_world[i]) - screen).norm();
    if (d <= best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

bool GrabLinkAt(const ViewTransform& view, const Session& s, const Eigen::Vector2d& screen, double radius_px,
                RequestQueue& q) {
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, s.sim().true_state());
  const Eigen::Vector2d w = view.to_world(screen);
  int best = -1;
  double best_d = radius_px / view.pixels_per_meter;
  Eigen::Vector2d best_point = w;
  for (std::size_t i = 0; i < g.links.size(); ++i) {
    const Eigen::Vector2d a = g.links[i].tail, b = g.links[i].head, ab = b - a;
    const double u = std::clamp((w - a).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0., 1.);
    const Eigen::Vector2d p = a + u * ab;
    const double d = (w - p).norm();
    if (d <= best_d) {
      best_d = d;
      best = static_cast<int>(i);
      best_point = p;
    }
  }
  if (best < 0) return false;
  const LinkSegment& k = g.links[best];
  const Eigen::Vector2d e(std::cos(k.theta), std::sin(k.theta));
  Perturbation p;
  p.link = best;
  p.local = Eigen::Vector2d((best_point - 0.5 * (k.tail + k.head)).dot(e), 0.);  // on the link's axis
  p.target = w;
  q.post(SetDrag{p});
  return true;
}

void DragTo(const ViewTransform& view, const Session& s, const Eigen::Vector2d& screen, RequestQueue& q) {
  if (!s.drag()) return;
  Perturbation p = *s.drag();
  const Eigen::Vector2d w = view.to_world(screen);
  if (w == p.target) return;  // nothing new to record
  p.target = w;
  q.post(SetDrag{p});
}

void ReleaseDragAt(RequestQueue& q) { q.post(ReleaseDrag{}); }

Obstacle ObstacleFromDrag(Obstacle::Type type, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Obstacle o;
  o.type = type;
  if (type == Obstacle::Type::kCircle) {
    o.x = a.x();
    o.y = a.y();
    o.r = (b - a).norm();
  } else {
    o.x = 0.5 * (a.x() + b.x());
    o.y = 0.5 * (a.y() + b.y());
    o.w = std::abs(b.x() - a.x());
    o.h = std::abs(b.y() - a.y());
    o.angle = 0.;
  }
  return o;
}

int ObstacleUnderPoint(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& w, double slack,
                       double t) {
  for (int k = static_cast<int>(obstacles.size()); k-- > 0;) {  // the last drawn is on top
    const Obstacle& o = obstacles[k];
    if (!ObstacleActive(o, t)) continue;
    const Eigen::Vector2d d = w - Eigen::Vector2d(o.x, o.y);
    if (o.type == Obstacle::Type::kCircle) {
      if (d.norm() <= o.r + slack) return k;
      continue;
    }
    const double c = std::cos(o.angle), s = std::sin(o.angle);
    const double u = c * d.x() + s * d.y(), v = -s * d.x() + c * d.y();  // in the box's frame
    if (std::abs(u) <= 0.5 * o.w + slack && std::abs(v) <= 0.5 * o.h + slack) return k;
  }
  return -1;
}

double JointPickRadius(const ViewTransform& view, double content_scale) {
  // Half the distance between neighbouring joints (2l apart) at most, so the nearest one always wins.
  return std::max(6. * content_scale, std::min(14. * content_scale, view.to_pixels(0.06)));
}

bool ClickAt(const ViewTransform& view, const Session& s, const Eigen::Vector2d& screen, double content_scale,
             RequestQueue& q, const FailureSpec& as) {
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, s.sim().true_state());
  const int j = JointUnderPoint(view, g.joints, screen, JointPickRadius(view, content_scale));
  if (j < 0) return false;
  q.post(ToggleJoint{j, as});
  return true;
}

void TargetAt(const ViewTransform& view, const Eigen::Vector2d& screen, RequestQueue& q) {
  q.post(SetTarget{view.to_world(screen)});
}

void SteerFrame(const SteerKeys& keys, const GamepadInput& pad, double dt, const SteeringLimits& limits,
                SteeringState& state, const Session& s, RequestQueue& q) {
  OperatorCommand pad_cmd;
  const bool pad_active = CommandFromGamepad(pad, limits, &pad_cmd);
  const OperatorReference* r = s.operator_reference();
  if (!keys.any() && !pad_active) {
    // A released turn key: the turn rate decays to zero (unless a target steers).
    if (state.turn_decaying && r && !r->target_mode()) {
      const OperatorCommand c = SteerFromKeys({}, s.operator_command(), dt, limits);
      q.post(SetOperatorCommand{c});
      state.turn_decaying = c.turn_rate != 0.;
    } else {
      state.turn_decaying = false;
    }
    return;
  }
  OperatorCommand start = s.operator_command();
  if (!r) {
    // Taking over from a scripted reference: carry on at its speed, straight ahead.
    const Eigen::Vector3d& wd = s.sim().last_row().ref.wd;
    start.speed = std::clamp(wd.head<2>().norm(), 0., limits.max_speed);
    start.turn_rate = 0.;
  } else if (r->target_mode()) {
    start = r->command();
  }
  OperatorCommand cmd = pad_active ? pad_cmd : SteerFromKeys(keys, start, dt, limits);
  const bool turning = keys.left || keys.right;
  if (!pad_active && !turning && !state.turn_decaying && !keys.stop)
    cmd.turn_rate = start.turn_rate;  // W/S only
  state.turn_decaying = !pad_active && (turning || state.turn_decaying) && cmd.turn_rate != 0.;
  if (!r)
    q.post(UseOperator{cmd});
  else
    q.post(SetOperatorCommand{cmd});
}

}  // namespace snakesim
