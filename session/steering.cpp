#include "session/steering.h"

#include <algorithm>
#include <cmath>

namespace snakesim {

namespace {
double Towards(double v, double target, double step) {
  return v < target ? std::min(target, v + step) : std::max(target, v - step);
}
double DeadZone(double a, double dz) {
  if (std::abs(a) < dz) return 0.;
  return std::copysign((std::abs(a) - dz) / (1. - dz), a);
}
}  // namespace

OperatorCommand SteerFromKeys(const SteerKeys& k, const OperatorCommand& cur, double dt,
                              const SteeringLimits& L) {
  OperatorCommand c = cur;
  if (k.stop) return OperatorCommand{};
  if (k.forward && !k.back) c.speed = std::min(L.max_speed, c.speed + L.accel * dt);
  if (k.back && !k.forward) c.speed = std::max(0., c.speed - L.accel * dt);
  double turn_target = 0.;
  if (k.left && !k.right) turn_target = L.max_turn;
  if (k.right && !k.left) turn_target = -L.max_turn;
  c.turn_rate = Towards(c.turn_rate, turn_target, L.turn_accel * dt);
  c.speed = std::clamp(c.speed, 0., L.max_speed);
  return c;
}

bool CommandFromGamepad(const GamepadInput& pad, const SteeringLimits& L, OperatorCommand* out) {
  if (!pad.present) return false;
  const double fwd = DeadZone(-pad.axes[1], L.dead_zone);
  double turn = DeadZone(-pad.axes[0], L.dead_zone);
  if (turn == 0.) turn = DeadZone(-pad.axes[2], L.dead_zone);
  if (fwd == 0. && turn == 0.) return false;
  out->speed = L.max_speed * std::max(0., fwd);
  out->turn_rate = L.max_turn * turn;
  return true;
}

}  // namespace snakesim
