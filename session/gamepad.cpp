#include "session/gamepad.h"

namespace snakesim::gamepad {

namespace {
// True on the frame the button goes down.
bool Pressed(const unsigned char* buttons, int b, bool* was_down) {
  const bool down = buttons[b] == kPress;
  const bool pressed = down && !*was_down;
  *was_down = down;
  return pressed;
}
}  // namespace

GamepadInput FromState(const float* axes, const unsigned char* buttons, const char* name, Edges* edges) {
  GamepadInput in;
  in.present = true;
  in.name = name ? name : "";
  for (int a = 0; a < kAxes; ++a) in.axes[a] = axes[a];
  in.start = Pressed(buttons, kButtonStart, &edges->start);
  in.stop = Pressed(buttons, kButtonB, &edges->b);
  in.reset = Pressed(buttons, kButtonBack, &edges->back);
  return in;
}

}  // namespace snakesim::gamepad
