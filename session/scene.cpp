#include "session/scene.h"

#include <algorithm>
#include <cmath>

#include "session/session.h"
#include "sim/snake_dynamics.h"
#include "sim/snake_model.h"

namespace snakesim {

SnakeGeometry SnakeGeometryOf(const RobotParams& robot, const State& x) {
  SnakeGeometry g;
  const SnakeModel model(robot, FrictionParams{});
  const std::vector<LinkPose> poses = model.links(x);
  g.head = x.q.head<2>();
  g.heading = x.q(2);
  g.lo = g.hi = g.head;
  for (const LinkPose& p : poses) {
    const Eigen::Vector2d e(std::cos(p.theta), std::sin(p.theta));
    LinkSegment s{p.p - robot.l * e, p.p + robot.l * e, p.theta};
    g.links.push_back(s);
    g.lo = g.lo.cwiseMin(s.tail).cwiseMin(s.head);
    g.hi = g.hi.cwiseMax(s.tail).cwiseMax(s.head);
  }
  for (std::size_t i = 0; i + 1 < g.links.size(); ++i) g.joints.push_back(g.links[i].tail);
  return g;
}

namespace {

// Positions [from, end) of a history, every k-th so that about max_points remain.
std::vector<Eigen::Vector2d> Path(const std::vector<double>& x, const std::vector<double>& y,
                                  std::size_t from, std::size_t end, std::size_t max_points) {
  std::vector<Eigen::Vector2d> pts;
  end = std::min(end, x.size());
  const std::size_t n = end - std::min(from, end);
  const std::size_t stride = std::max<std::size_t>(1, n / std::max<std::size_t>(1, max_points));
  for (std::size_t i = from; i < end; i += stride) pts.emplace_back(x[i], y[i]);
  return pts;
}

}  // namespace

Scene DescribeScene(const Session& s, const SceneOptions& o) {
  Scene sc;
  const History& h = o.history ? *o.history : s.history();
  const TraceRow* at = o.at;
  const double t = at ? at->t : s.sim().time();
  const std::size_t from = h.first_at_or_after(t - o.trail_seconds);
  const std::size_t end = at ? h.first_at_or_after(t + 1e-9) : h.size();
  if (o.trail && !h.empty()) sc.trail = Path(h.x_h, h.y_h, from, end, o.max_path_points);
  if (o.reference) {
    if (!h.empty()) sc.reference_behind = Path(h.xr, h.yr, from, end, o.max_path_points);
    if (at) {
      const std::size_t ahead = h.first_at_or_after(t + o.ahead_seconds);
      for (std::size_t i = end; i < ahead;
           i += std::max<std::size_t>(1, (ahead - end) / std::max(1, o.ahead_samples)))
        sc.reference_ahead.emplace_back(h.xr[i], h.yr[i]);
    } else {
      for (const Eigen::Vector3d& w : s.preview(o.ahead_seconds, o.ahead_samples))
        sc.reference_ahead.push_back(w.head<2>());
    }
  }
  const OperatorReference* op = s.operator_reference();
  if (!at && op && op->target_mode()) sc.target = op->target();
  const RobotParams& robot = s.scenario().robot;
  const State& x = at ? at->x : s.sim().true_state();
  const TraceRow& row = at ? *at : s.sim().last_row();
  sc.body = SnakeGeometryOf(robot, x);
  for (int j = 0; j < robot.n - 1; ++j) {
    sc.failed.push_back(at ? j < static_cast<int>(at->failed.size()) && at->failed[j] : s.joint_failed(j));
    const std::optional<FailureMode> m = s.joint_fault(j);
    sc.fault.push_back(at  ? (j < static_cast<int>(at->fault.size()) ? at->fault[j]
                              : sc.failed.back()                     ? 1
                                                                     : 0)
                       : m ? FaultCode(*m)
                           : 0);
  }
  // (A recorded row carries no declarations: drawn as the oracle's.)
  const bool oracle = s.scenario().diagnosis.detector == DetectorKind::kOracle || (at && at->known.empty());
  for (int j = 0; j < robot.n - 1; ++j)
    sc.known.push_back(oracle ? sc.failed[static_cast<size_t>(j)]
                              : j < static_cast<int>(row.known.size()) && row.known[static_cast<size_t>(j)]);
  if (o.ghost && row.estimate.q.size() == x.q.size() && s.scenario().estimator != EstimatorKind::kTruth)
    sc.ghost = SnakeGeometryOf(robot, row.estimate);
  if (o.friction) {
    const auto fr = LinkFriction<double>(robot, s.scenario().plant_friction, x.q, x.qd);
    for (std::size_t i = 0; i < sc.body.links.size(); ++i) {
      const Eigen::Vector2d c = 0.5 * (sc.body.links[i].tail + sc.body.links[i].head);
      const Eigen::Vector2d f = fr.F.col(static_cast<Eigen::Index>(i));
      sc.friction.emplace_back(c, c + o.friction_scale * f);
    }
  }
  if (o.reference && row.ref.w.allFinite() && (at || s.rows() > 0)) sc.reference_pose = row.ref.w;
  sc.obstacles = s.scenario().plant.world.obstacles;
  const double t_shown = at ? at->t : s.sim().time();
  for (const Obstacle& ob : sc.obstacles) sc.obstacle_present.push_back(ObstacleActive(ob, t_shown));
  for (Eigen::Index i = 0; i < row.contact_force.size(); ++i)
    sc.in_contact.push_back(row.contact_force(i) > 0.);
  if (!at)
    if (const std::optional<Eigen::Vector2d> p = s.drag_point()) sc.drag.emplace(*p, s.drag()->target);
  return sc;
}

}  // namespace snakesim
