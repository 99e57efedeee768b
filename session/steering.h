#pragma once
// Live steering of the operator reference (sim/operator_reference.h) from the keyboard or a gamepad.
//   Keyboard (held): forward/back ramp the speed u by ±accel·dt within [0, max_speed]; left/right ramp the
//   turn rate ω towards ±max_turn at turn_accel, and back to 0 when released; stop sets u = ω = 0.
//   Gamepad (ui/gamepad.h): left stick up gives u = max_speed·(−a_y), the left stick's x (or the right
//   stick's) gives ω = −max_turn·a_x, each past a dead zone; B stops.
#include "sim/operator_reference.h"

namespace snakesim {

struct SteeringLimits {
  double max_speed = 0.2;   // [m/s]
  double max_turn = 0.6;    // [rad/s]
  double accel = 0.1;       // [m/s per s of holding]
  double turn_accel = 2.0;  // [rad/s per s of holding]
  double dead_zone = 0.15;  // gamepad stick
};

// What the keyboard steering remembers between frames: after a turn key is released the turn rate decays
// to zero (a turn rate set otherwise — the scenario's, the panel's slider — is left alone).
struct SteeringState {
  bool turn_decaying = false;
};

struct SteerKeys {
  bool forward = false, back = false, left = false, right = false, stop = false;
  bool any() const { return forward || back || left || right || stop; }
};

// The keyboard command after holding `keys` for dt seconds from `current`.
OperatorCommand SteerFromKeys(const SteerKeys& keys, const OperatorCommand& current, double dt,
                              const SteeringLimits& limits = {});

struct GamepadInput {
  bool present = false;
  float axes[6] = {0, 0, 0, 0, 0, 0};  // GLFW order: left x, left y, right x, right y, left trigger, right
  bool start = false;                  // Start pressed this frame: play / pause
  bool stop = false;                   // B pressed this frame: stop the operator reference (u = ω = 0)
  bool reset = false;                  // Back pressed this frame: reset the run
  const char* name = "";
};

// True (and *out set) when a stick is deflected past the dead zone: the gamepad then overrides the keys.
bool CommandFromGamepad(const GamepadInput& pad, const SteeringLimits& limits, OperatorCommand* out);

}  // namespace snakesim
