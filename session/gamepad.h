#pragma once
// A gamepad as the UI sees it: GLFW's gamepad state (glfwGetGamepadState: the SDL_GameControllerDB layout,
// 6 axes in [−1, 1], 15 buttons) turned into GamepadInput (ui/steering.h), which CommandFromGamepad maps to
// the operator command. Plain C++ with GLFW's numbering mirrored here (the app checks that they match at
// compile time), so that tests drive it without a device.
#include "session/steering.h"

namespace snakesim::gamepad {

constexpr int kAxes = 6, kButtons = 15;
constexpr int kAxisLeftX = 0, kAxisLeftY = 1, kAxisRightX = 2;
constexpr int kButtonB = 1, kButtonBack = 6, kButtonStart = 7;
constexpr unsigned char kPress = 1;

// What the reader remembers between frames: buttons act on the press, not while held.
struct Edges {
  bool start = false, b = false, back = false;
};

// One frame's input from one gamepad's state (axes[kAxes], buttons[kButtons], as GLFWgamepadstate).
GamepadInput FromState(const float* axes, const unsigned char* buttons, const char* name, Edges* edges);

}  // namespace snakesim::gamepad
