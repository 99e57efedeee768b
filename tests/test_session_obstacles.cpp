// The world tools at the session level (session/requests.h AddObstacle, MoveObstacle, RemoveObstacle,
// SetJointLimits; sim/box2d_plant.h set_obstacles, set_joint_limits): an obstacle added live in the robot's
// way is touched, a deleted one is gone, the model plant refuses them, a reset keeps them, the timeline's
// resimulation is the same run to the last bit, and joint stops switched on live hold the joints.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "io/trace_csv.h"
#include "session/registry.h"
#include "session/requests.h"
#include "session/scene.h"
#include "session/session.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

std::vector<std::string> ObstacleApply(Session& s, Request r) {
  RequestQueue q;
  q.post(std::move(r));
  return ApplyRequests(s, q);
}

Obstacle ObstacleCircle(double x, double y, double r) {
  Obstacle o;
  o.type = Obstacle::Type::kCircle;
  o.x = x;
  o.y = y;
  o.r = r;
  return o;
}

// Steps s `steps` times; returns the number of steps with any contact force.
int ObstacleStepsInContact(Session& s, int steps) {
  int touching = 0;
  for (int k = 0; k < steps; ++k) {
    EXPECT_TRUE(s.step()) << s.sim().divergence_message();
    touching += s.sim().last_row().contact_force.maxCoeff() > 0.;
  }
  return touching;
}

TEST(SessionObstacles, AnObstacleAddedInTheWayIsTouchedAndADeletedOneIsGone) {
  Scenario sc = test::Default();          // Box2D, the operator reference along +x from the origin at 0.1 m/s
  sc.plant.box2d.self_collision = false;  // contacts come from the obstacle alone
  Session s(sc);
  EXPECT_EQ(ObstacleStepsInContact(s, 1000), 0);
  const std::vector<std::string> m = ObstacleApply(s, AddObstacle{ObstacleCircle(0.5, 0.0, 0.08)});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "obstacle 1 added: circle at (0.50, 0.00) m, r = 0.08 m");
  ASSERT_EQ(s.scenario().plant.world.obstacles.size(), 1u);
  EXPECT_EQ(DescribeScene(s, SceneOptions{}).obstacles.size(), 1u);
  const int touching = ObstacleStepsInContact(s, 6000);
  EXPECT_GT(touching, 100) << "the robot never touched the circle in its way";
  // Delete it: no contact from then on, and the scene no longer has it.
  const std::vector<std::string> d = ObstacleApply(s, RemoveObstacle{0});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], "obstacle 1 deleted");
  // The world keeps it with the time it went (a replay and a saved scenario show it until then).
  ASSERT_EQ(s.scenario().plant.world.obstacles.size(), 1u);
  EXPECT_EQ(s.scenario().plant.world.obstacles[0].until, s.sim().time());
  EXPECT_EQ(DescribeScene(s, SceneOptions{}).obstacle_present, std::vector<char>{0});
  ObstacleStepsInContact(s, 1);  // the step of the deletion (contacts of the body destroyed are gone)
  EXPECT_EQ(ObstacleStepsInContact(s, 2000), 0);
  // Out-of-range indices are refused with a message.
  const std::vector<std::string> bad = ObstacleApply(s, RemoveObstacle{3});
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_TRUE(IsErrorMessage(bad[0])) << bad[0];
}

TEST(SessionObstacles, MovingAnObstacleOntoTheRobotPushesIt) {
  Scenario sc = test::Default();
  sc.plant.box2d.self_collision = false;
  Session s(sc);
  ObstacleStepsInContact(s, 500);
  ObstacleApply(s, AddObstacle{ObstacleCircle(0., 2., 0.1)});  // far away
  EXPECT_EQ(ObstacleStepsInContact(s, 200), 0);
  const Eigen::Vector2d head = s.sim().true_state().q.head<2>();
  ObstacleApply(s, MoveObstacle{0, head + Eigen::Vector2d(0., 0.12)});
  EXPECT_EQ(s.scenario().plant.world.obstacles[0].x, head.x() + 0.);
  EXPECT_GT(ObstacleStepsInContact(s, 1000), 0);
  // A reset keeps the world the user built.
  ObstacleApply(s, ResetRun{});
  EXPECT_EQ(s.scenario().plant.world.obstacles.size(), 1u);
  // A bad shape is refused and changes nothing.
  Obstacle bad = ObstacleCircle(0., 0., -1.);
  const std::vector<std::string> m = ObstacleApply(s, AddObstacle{bad});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(IsErrorMessage(m[0])) << m[0];
  EXPECT_NE(m[0].find("world.obstacles[1].r"), std::string::npos) << m[0];
  EXPECT_EQ(s.scenario().plant.world.obstacles.size(), 1u);
}

TEST(SessionObstacles, TheModelPlantRefusesObstaclesWithAMessage) {
  Scenario sc = test::Default();
  sc.plant.type = PlantType::kModel;
  Session s(sc);
  const std::vector<std::string> m = ObstacleApply(s, AddObstacle{ObstacleCircle(0.5, 0., 0.1)});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(IsErrorMessage(m[0])) << m[0];
  EXPECT_NE(m[0].find("Box2D plant"), std::string::npos) << m[0];
  EXPECT_TRUE(s.scenario().plant.world.obstacles.empty());
}

TEST(SessionObstacles, JointStopsSwitchedLiveHoldTheJointsAndAreKeptByAReset) {
  Scenario sc = test::Default();  // joint stops off; the serpenoid swings the joints beyond 0.3 rad
  Session s(sc);
  for (int k = 0; k < 3000; ++k) ASSERT_TRUE(s.step());
  EXPECT_GT(s.sim().true_state().q.tail(sc.robot.n - 1).cwiseAbs().maxCoeff(), 0.4);
  const std::vector<std::string> m = ObstacleApply(s, SetJointLimits{true, 0.3});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "joint stops at ±17.2° (live)");
  EXPECT_TRUE(s.scenario().plant.box2d.joint_limits);
  EXPECT_EQ(s.scenario().plant.box2d.joint_limit, 0.3);
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(s.step()) << s.sim().divergence_message();  // pulled in
  double worst = 0.;
  for (int k = 0; k < 4000; ++k) {
    ASSERT_TRUE(s.step()) << s.sim().divergence_message();
    worst = std::max(worst, s.sim().true_state().q.tail(sc.robot.n - 1).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 0.3 + 0.02) << "the stops hold |φ_i| ≤ 0.3 rad (Box2D's limit slop)";
  ObstacleApply(s, ResetRun{});
  EXPECT_TRUE(s.scenario().plant.box2d.joint_limits) << "a reset keeps the stops";
  const std::vector<std::string> off = ObstacleApply(s, SetJointLimits{false, 0.3});
  EXPECT_EQ(off[0], "joint stops off (live)");
  const std::vector<std::string> bad = ObstacleApply(s, SetJointLimits{true, 4.});
  EXPECT_TRUE(IsErrorMessage(bad[0])) << bad[0];
  Scenario model = test::Default();
  model.plant.type = PlantType::kModel;
  Session sm(model);
  const std::vector<std::string> r = ObstacleApply(sm, SetJointLimits{true, 0.3});
  EXPECT_TRUE(IsErrorMessage(r[0])) << r[0];
  EXPECT_FALSE(sm.scenario().plant.box2d.joint_limits);
}

bool ObstacleSameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

TEST(SessionObstacles, TheTimelineResimulatesObstacleEditsBitForBit) {
  const Scenario sc = test::Default();
  struct Ev {
    long step;
    Request request;
  };
  Obstacle box;
  box.type = Obstacle::Type::kBox;
  box.x = 0.7;
  box.y = 0.1;
  box.w = 0.05;
  box.h = 0.6;
  box.angle = 0.2;
  const std::vector<Ev> ev = {
      {200, AddObstacle{ObstacleCircle(0.4, 0.05, 0.06)}},
      {400, AddObstacle{box}},
      {3000, MoveObstacle{0, Eigen::Vector2d(0.45, -0.1)}},
      {5000, RemoveObstacle{1}},
  };
  auto drive = [&](Session& s, long steps) {
    RequestQueue q;
    while (s.sim().steps() < steps) {
      for (const Ev& e : ev)
        if (e.step == s.sim().steps()) q.post(e.request);
      if (!q.empty()) ApplyRequests(s, q);
      ASSERT_TRUE(s.step()) << s.sim().divergence_message();
    }
  };
  Session a(sc, RegisteredReferences());
  drive(a, 7000);
  EXPECT_GT(a.metrics().get("contact_time"), 0.) << "the run touched the obstacles";
  const long k0 = 4000;
  RequestQueue q;
  q.post(ResumeFrom{test::RowOfStep(a, k0)});
  ApplyRequests(a, q);
  ASSERT_EQ(a.sim().steps(), k0);
  EXPECT_EQ(a.scenario().plant.world.obstacles.size(), 2u) << "the world as it was at that instant";
  Session b(sc, RegisteredReferences());
  drive(b, k0);
  EXPECT_TRUE(ObstacleSameBits(a.sim().true_state().q, b.sim().true_state().q));
  drive(a, 7000);
  drive(b, 7000);
  EXPECT_TRUE(ObstacleSameBits(a.sim().true_state().q, b.sim().true_state().q));
  EXPECT_TRUE(ObstacleSameBits(a.sim().true_state().qd, b.sim().true_state().qd));
  const int w = TraceWidth(sc.robot.n);
  std::vector<double> ra(w), rb(w);
  long differing = 0;
  ASSERT_EQ(a.rows(), b.rows());
  for (long k = 0; k < a.rows(); ++k) {
    ASSERT_TRUE(a.read_record(k, ra.data()) && b.read_record(k, rb.data()));
    differing += std::memcmp(ra.data(), rb.data(), sizeof(double) * ra.size()) != 0;
  }
  EXPECT_EQ(differing, 0);
}

}  // namespace
}  // namespace snakesim
