// GLFW's gamepad state to the front ends' input (session/gamepad.h): the sticks become a steering command
// past the dead zone, and the buttons act once per press.
#include <gtest/gtest.h>

#include "session/gamepad.h"
#include "session/steering.h"
#include "tests/test_support.h"

namespace snakesim {
namespace {

using test::PadState;

TEST(SessionGamepad, StateBecomesInputAndButtonsActOnThePress) {
  gamepad::Edges edges;
  PadState st;
  st.axes[gamepad::kAxisLeftY] = -1.f;   // stick pushed forward
  st.axes[gamepad::kAxisLeftX] = -0.5f;  // and to the left
  st.buttons[gamepad::kButtonStart] = gamepad::kPress;
  GamepadInput in = gamepad::FromState(st.axes, st.buttons, "test pad", &edges);
  EXPECT_TRUE(in.present);
  EXPECT_STREQ(in.name, "test pad");
  EXPECT_TRUE(in.start);
  EXPECT_FALSE(in.stop);
  OperatorCommand c;
  const SteeringLimits lim;
  ASSERT_TRUE(CommandFromGamepad(in, lim, &c));
  EXPECT_DOUBLE_EQ(c.speed, lim.max_speed);
  EXPECT_NEAR(c.turn_rate, lim.max_turn * (0.5 - lim.dead_zone) / (1. - lim.dead_zone), 1e-6);  // left: > 0
  // Held: no second press. Released and pressed again: a press.
  EXPECT_FALSE(gamepad::FromState(st.axes, st.buttons, "", &edges).start);
  st.buttons[gamepad::kButtonStart] = 0;
  EXPECT_FALSE(gamepad::FromState(st.axes, st.buttons, "", &edges).start);
  st.buttons[gamepad::kButtonStart] = gamepad::kPress;
  st.buttons[gamepad::kButtonB] = gamepad::kPress;
  in = gamepad::FromState(st.axes, st.buttons, nullptr, &edges);
  EXPECT_TRUE(in.start);
  EXPECT_TRUE(in.stop);
  EXPECT_STREQ(in.name, "");
  // Inside the dead zone the stick does nothing (the keys keep the say).
  PadState idle;
  idle.axes[gamepad::kAxisLeftX] = 0.1f;
  EXPECT_FALSE(CommandFromGamepad(gamepad::FromState(idle.axes, idle.buttons, "", &edges), lim, &c));
}

}  // namespace
}  // namespace snakesim
