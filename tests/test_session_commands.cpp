// The commands of the view (session/commands.h): a click on a joint's screen position fails it (at once, even
// paused) and a second click repairs it; a toggle twice while paused is a no-op.
#include <gtest/gtest.h>

#include <vector>

#include "session/commands.h"
#include "session/requests.h"
#include "session/scene.h"
#include "session/session.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Default;

// A view that shows the whole robot on a 1280×800 screen.
ViewTransform FitView(const Session& s) {
  ViewTransform v;
  const SnakeGeometry g = SnakeGeometryOf(s.scenario().robot, s.sim().true_state());
  v.fit(g.lo, g.hi, Eigen::Vector2d(0, 0), Eigen::Vector2d(1280, 800), 40.);
  return v;
}

TEST(SessionCommands, ClickAtAJointsScreenPositionFailsThatJoint) {
  Session s(Default());
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(s.step());
  const ViewTransform v = FitView(s);
  const std::vector<Eigen::Vector2d> joints = JointScreenPositions(v, s);
  ASSERT_EQ(joints.size(), 9u);
  RequestQueue q;
  ASSERT_TRUE(ClickAt(v, s, joints[4] + Eigen::Vector2d(2., -1.), 1., q));  // a couple of pixels off
  ApplyRequests(s, q);
  EXPECT_TRUE(s.joint_failed(4));  // shown failed at once, even while paused
  for (int j = 0; j < 9; ++j)
    if (j != 4) {
      EXPECT_FALSE(s.joint_failed(j)) << j;
    }
  ASSERT_TRUE(s.step());
  EXPECT_TRUE(s.sim().failed()[4]);
  EXPECT_TRUE(s.sim().last_row().failed[4]);
  EXPECT_EQ(s.sim().last_row().tau(4), 0.);
  // Nothing under an empty spot; a second click on the joint repairs it.
  EXPECT_FALSE(ClickAt(v, s, Eigen::Vector2d(5., 5.), 1., q));
  ASSERT_TRUE(ClickAt(v, s, JointScreenPositions(v, s)[4], 1., q));
  ApplyRequests(s, q);
  ASSERT_TRUE(s.step());
  EXPECT_FALSE(s.sim().failed()[4]);
}

TEST(SessionCommands, ToggleTwiceWhilePausedIsANoOp) {
  Session s(Default());
  RequestQueue q;
  q.post(ToggleJoint{2});
  q.post(ToggleJoint{2});
  ApplyRequests(s, q);
  ASSERT_TRUE(s.step());
  EXPECT_FALSE(s.sim().failed()[2]);
}

}  // namespace
}  // namespace snakesim
