#include "session/scene.h"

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

}  // namespace snakesim
