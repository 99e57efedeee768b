// Steering the operator reference (session/steering.h, session/commands.h): keys ramp speed and turn rate,
// the gamepad stick overrides them past a dead zone, the keys take over a scripted reference and turn it
// left, the scenario's own turn rate is left alone, and the operator restarts at the head.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "session/commands.h"
#include "session/requests.h"
#include "session/session.h"
#include "session/steering.h"
#include "sim/operator_reference.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::Default;

TEST(SessionSteering, KeysRampSpeedAndTurnRate) {
  SteeringLimits L;
  SteerKeys keys;
  keys.forward = keys.left = true;
  OperatorCommand c;
  for (int k = 0; k < 10; ++k) c = SteerFromKeys(keys, c, 0.1, L);
  EXPECT_NEAR(c.speed, std::min(L.max_speed, 1.0 * L.accel), 1e-12);
  EXPECT_NEAR(c.turn_rate, L.max_turn, 1e-12);
  keys = {};
  keys.right = true;
  c = SteerFromKeys(keys, c, 0.1, L);
  EXPECT_LT(c.turn_rate, L.max_turn);
  for (int k = 0; k < 20; ++k) c = SteerFromKeys(SteerKeys{}, c, 0.1, L);  // released: back to straight
  EXPECT_EQ(c.turn_rate, 0.);
  keys = {};
  keys.stop = true;
  c = SteerFromKeys(keys, c, 0.1, L);
  EXPECT_EQ(c.speed, 0.);
}

TEST(SessionSteering, GamepadStickOverridesWithADeadZone) {
  GamepadInput pad;
  pad.present = true;
  OperatorCommand c;
  pad.axes[0] = 0.05f;
  EXPECT_FALSE(CommandFromGamepad(pad, {}, &c));
  pad.axes[1] = -1.f;  // stick up
  pad.axes[0] = -1.f;  // stick left
  ASSERT_TRUE(CommandFromGamepad(pad, {}, &c));
  EXPECT_NEAR(c.speed, SteeringLimits{}.max_speed, 1e-9);
  EXPECT_NEAR(c.turn_rate, SteeringLimits{}.max_turn, 1e-9);
}

TEST(SessionSteering, SteeringKeysTakeOverAndTurnTheOperatorReferenceLeft) {
  Scenario sc = Default();
  sc.reference.kind = ReferenceKind::kStraight;  // start scripted
  sc.reference.speed = 0.05;
  Session s(sc);
  RequestQueue q;
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(s.step());
  ASSERT_EQ(s.reference_mode(), ReferenceMode::kScripted);
  const double theta0 = s.sim().last_row().ref.w(2);
  SteerKeys left;
  left.left = true;
  SteeringState st;
  for (int frame = 0; frame < 60; ++frame) {  // one second of holding A at 60 frames per second
    SteerFrame(left, {}, 1. / 60., SteeringLimits{}, st, s, q);
    ApplyRequests(s, q);
    s.advance(1. / 60., 1.);
  }
  ASSERT_EQ(s.reference_mode(), ReferenceMode::kOperator);
  EXPECT_GT(s.operator_command().turn_rate, 0.5);
  EXPECT_NEAR(s.operator_command().speed, 0.05, 1e-9);  // took over at the scripted reference's speed
  const double theta1 = s.sim().last_row().ref.w(2);
  EXPECT_GT(theta1 - theta0, 0.3);  // the reference heading turned left (counter-clockwise)
  // Released: the turn rate decays to zero and the heading stops changing.
  for (int frame = 0; frame < 60; ++frame) {
    SteerFrame({}, {}, 1. / 60., SteeringLimits{}, st, s, q);
    ApplyRequests(s, q);
    s.advance(1. / 60., 1.);
  }
  EXPECT_EQ(s.operator_command().turn_rate, 0.);
}

TEST(SessionSteering, TheScenariosOwnTurnRateIsLeftAlone) {
  Session s(Default());  // the default's operator reference turns at 0.02 rad/s
  ASSERT_EQ(s.reference_mode(), ReferenceMode::kOperator);
  const double w = s.operator_command().turn_rate;
  ASSERT_NE(w, 0.);
  SteeringState st;
  RequestQueue q;
  for (int frame = 0; frame < 30; ++frame) {
    SteerFrame({}, {}, 1. / 60., SteeringLimits{}, st, s, q);
    ApplyRequests(s, q);
  }
  EXPECT_EQ(s.operator_command().turn_rate, w);
}

TEST(SessionSteering, OperatorRestartsAtTheHeadAndPreviewDoesNotAdvanceIt) {
  Session s(Default());
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(s.step());
  RequestQueue q;
  q.post(UseOperator{OperatorCommand{0.1, 0.2}});
  ApplyRequests(s, q);
  const OperatorReference* r = s.operator_reference();
  ASSERT_NE(r, nullptr);
  EXPECT_LT((r->pose() - s.head_pose()).norm(), 1e-12);
  const std::vector<Eigen::Vector3d> ahead = s.preview(5., 11);
  ASSERT_EQ(ahead.size(), 11u);
  EXPECT_NEAR(ahead.back()(2) - ahead.front()(2), 0.2 * 5., 1e-9);  // θ̇ = ω
  EXPECT_LT((r->pose() - s.head_pose()).norm(), 1e-12);             // the live reference did not move
  // A target drags the operator reference towards it.
  q.post(SetTarget{s.head_pose().head<2>() + Eigen::Vector2d(0., 1.)});
  ApplyRequests(s, q);
  EXPECT_TRUE(s.operator_reference()->target_mode());
  q.post(ClearTarget{});
  ApplyRequests(s, q);
  EXPECT_FALSE(s.operator_reference()->target_mode());
}

}  // namespace
}  // namespace snakesim
